"""The normalised JSON form of a material table: exact round trips, validated reading."""
import json

import numpy as np
import pytest

from legacy_gl.addon.materials.normalised_json import read_table, write_table
from legacy_gl.addon.materials.table import MaterialTable, SourceLocation, TableEntry, TableError, gl_material

HERE = SourceLocation("made.csv", 7)


def _table(values) -> MaterialTable:
    entries = [TableEntry(f"m{i}", gl_material(HERE, *row)) for i, row in enumerate(values)]
    return MaterialTable(entries, provenance="made in the test")


def test_a_table_written_and_read_back_has_the_same_float32_bits(tmp_path):
    rng = np.random.default_rng(5)
    rows = [(rng.uniform(-2, 2, 4), rng.random(4), rng.random(4), rng.random(4), float(rng.uniform(0, 128)))
            for _ in range(200)]
    rows = [tuple(list(c) for c in row[:4]) + (row[4],) for row in rows]
    table = _table(rows)
    write_table(table, tmp_path / "t.json")
    again = read_table(tmp_path / "t.json")
    assert again.problems == []
    assert again.entries == table.entries
    for before, after in zip(table.entries, again.entries):
        bits = np.array(before.front.ambient, np.float32).view(np.uint32)
        assert (bits == np.array(after.front.ambient, np.float32).view(np.uint32)).all()


def test_a_bad_entry_is_reported_with_its_line_and_skipped(tmp_path):
    table = _table([((0, 0, 0, 1), (1, 1, 1, 1), (0, 0, 0, 1), (0, 0, 0, 1), 10.0)] * 2)
    table.entries[1] = TableEntry("second", table.entries[0].front)
    write_table(table, tmp_path / "t.json")
    plain = json.loads((tmp_path / "t.json").read_text())
    plain["materials"][1]["front"]["shininess"] = 300.0
    (tmp_path / "t.json").write_text(json.dumps(plain, indent=1))
    again = read_table(tmp_path / "t.json")
    assert [entry.name for entry in again.entries] == ["m0"]
    [problem] = again.problems
    assert "outside GL's 0–128" in str(problem) and problem.where.line > 1


@pytest.mark.parametrize("text, cause", [("{", "Expecting"), ('{"format": "x"}', "not a legacy-gl-material-table")])
def test_a_file_that_is_no_table_is_refused_whole(tmp_path, text, cause):
    (tmp_path / "t.json").write_text(text)
    with pytest.raises(TableError, match=cause):
        read_table(tmp_path / "t.json")
