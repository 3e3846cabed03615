"""Never silently wrong: every GL entry point and capability classified, and the import doing what
its class says.

* the table (``gl_classification``): every entry point <GL/gl.h> declares is in exactly one row,
  every capability Mesa's glEnable accepts too, and the README holds the table it generates;
* the library answers each as its class says: modelled ones are implemented, harmless ones
  warn, the others refuse (at the call, or at the first draw their state changes);
* against Mesa (``unmodelled_cases``): each harmless case leaves Mesa's frame as it is, each
  refused feature Mesa draws differently changes it; the import passes the first and stops
  at the second with the position of the call that set the state and of the draw it changes;
  with ``approximate`` it warns and draws the frame without it;
* the import command: exit status 2 with the position, or with --approximate 0 and the warning
  on standard error.
"""
from __future__ import annotations

import re

import numpy as np
import pytest

from command_line import ROOT, legacygl
from legacy_gl.addon.gl.enums import GL_LINES, GL_TRIANGLES
from legacy_gl.addon.script.libraries import gl_classification
from legacy_gl.addon.script.libraries.declarations import declared_functions, header_constant
from legacy_gl.addon.script.libraries.gl_classification import HARMLESS, MODELLED, UNMODELLED
from legacy_gl.addon.script.libraries.gl_library import GLLibrary
from legacy_gl.addon.script.runtime.interface import NotModelledError, ScriptContext, SourcePosition
from test_script_gl import ArrayPointer, Session
from unmodelled_cases import write_programs

GL = {name: header_constant("gl.h", name) for name in (
    "GL_BLEND", "GL_SRC_ALPHA", "GL_ONE", "GL_ZERO", "GL_ONE_MINUS_SRC_ALPHA", "GL_DEPTH_TEST", "GL_GREATER",
    "GL_LESS", "GL_FOG", "GL_LINE_SMOOTH", "GL_LINE_STIPPLE", "GL_DITHER", "GL_COLOR_BUFFER_BIT", "GL_DEPTH_BUFFER_BIT",
    "GL_ENABLE_BIT", "GL_RENDER", "GL_SELECT", "GL_POLYGON_STIPPLE", "GL_CULL_FACE", "GL_FRONT_AND_BACK",
    "GL_LINE", "GL_INVALID_ENUM", "GL_COMPILE")}


# ---- the table ------------------------------------------------------------------------------

def test_every_declared_gl_entry_point_is_in_exactly_one_row():
    names = declared_functions("gl.h")
    assert len(names) > 400
    unclassified = [name for name in names if not gl_classification.rows_of(name)]
    twice = [name for name in names if len(gl_classification.rows_of(name)) > 1]
    assert unclassified == [] and twice == []
    assert sum(gl_classification.counts().values()) == len(names)
    # every row's pattern names something (a typo in a pattern would leave an entry point out)
    assert all(gl_classification.row_names(row) for row in gl_classification.ROWS if row.names)


def test_each_capability_is_a_gl_h_constant_in_one_row():
    named = [name for row in gl_classification.ROWS for name in row.capabilities]
    assert len(named) == len(set(named)) == len(gl_classification.capabilities())
    assert all(header_constant("gl.h", name) for name in named)


def test_unmodelled_rows_say_where_they_are_refused():
    for row in gl_classification.ROWS:
        assert row.kind in gl_classification.CLASSES and row.rule
        if row.kind == UNMODELLED:
            assert row.refused in ("call", "draw") and row.reason, row
        if row.kind == HARMLESS:
            assert row.reason, row


def test_the_readme_holds_the_generated_table():
    readme = (ROOT / "README.md").read_text()
    assert gl_classification.readme_section(readme) == gl_classification.readme_table(), \
        "README.md is out of date: python -m legacy_gl.addon.script.libraries.gl_classification"
    for row in gl_classification.ROWS:  # and names every family with its class
        assert f"| {row.family} | {row.kind}" in readme


def test_the_readme_generator_can_fail(tmp_path):
    readme = tmp_path / "README.md"
    readme.write_text(f"intro\n{gl_classification.README_BEGIN}\nstale\n{gl_classification.README_END}\nend\n")
    assert gl_classification.readme_section(readme.read_text()) == "stale"
    assert gl_classification.rewrite_readme(readme) and not gl_classification.rewrite_readme(readme)
    text = readme.read_text()
    assert gl_classification.readme_section(text) == gl_classification.readme_table() and text.endswith("end\n")


def test_the_library_answers_each_entry_point_as_its_class_says():
    library = GLLibrary(ScriptContext())
    argument_dependent = set(library.unmodelled.functions())
    for name in declared_functions("gl.h"):
        row = gl_classification.classify(name)
        origin = library.functions[name].__qualname__
        if name in argument_dependent:
            # modelled state kept beside the argument-dependent state: the stipple pattern, fog, blending
            assert row.kind != MODELLED or name == "glGetPolygonStipple" or row.family in ("fog", "blending"), name
        elif row.kind == MODELLED:
            assert not origin.startswith("unmodelled_entry_point"), f"{name} is modelled but not implemented"
        elif row.kind == HARMLESS:
            assert origin == "unmodelled_entry_point.<locals>.ignored", name
        else:
            assert row.refused == "call" and origin == "unmodelled_entry_point.<locals>.refused", name


def test_harmless_entry_points_warn_and_refused_ones_refuse_unless_approximating():
    session = Session()
    approximating = GLLibrary(ScriptContext(position=SourcePosition("scene.c", 2, 3)), approximate=True)
    for name in declared_functions("gl.h"):
        origin = session.gl.functions[name].__qualname__
        if origin.endswith(".ignored"):
            assert session.call(name) == 0
            assert session.context.log[-1].text.startswith(f"{name} ignored: ")
        elif origin.endswith(".refused"):
            row = gl_classification.classify(name)
            with pytest.raises(NotModelledError, match=re.escape(f"{name}: {row.reason}")) as caught:
                session.call(name)
            assert caught.value.approximable == row.approximable
            if row.approximable:
                approximating.functions[name]()
                assert approximating.context.log[-1].text == f"{name}: {row.reason}; ignored (approximating)"
            else:
                with pytest.raises(NotModelledError):
                    approximating.functions[name]()


def test_capabilities_are_answered_as_classified():
    session = Session()
    for value, (name, row) in gl_classification.capabilities().items():
        errors = len(session.gl.state.errors)
        if row.kind == UNMODELLED and row.refused == "call":
            with pytest.raises(NotModelledError, match=re.escape(f"glEnable({name}): {row.reason}")):
                session.call("glEnable", value)
            assert session.call("glIsEnabled", value) == 0
            continue
        session.call("glEnable", value)
        if row.kind == MODELLED and row.family == "imaging subset":  # as Mesa: GL_INVALID_ENUM
            assert session.gl.state.errors[-1].code == GL["GL_INVALID_ENUM"]
            continue
        assert len(session.gl.state.errors) == errors, name
        assert session.call("glIsEnabled", value) == 1, name
        session.call("glDisable", value)
        assert session.call("glIsEnabled", value) == 0, name


# ---- argument-dependent state, through the library ----------------------------------------

def _at(session: Session, line: int, name: str, *args):
    """Calls ``name`` as if written at scene.c:LINE:5."""
    session.context.position = SourcePosition("scene.c", line, 5)
    converted = [ArrayPointer(a) if isinstance(a, list) else a for a in args]
    return session.functions[name](*converted)


def _triangle(session: Session, line: int, mode: int = GL_TRIANGLES) -> None:
    _at(session, line, "glBegin", mode)
    for x, y in ((0.0, 0.0), (1.0, 0.0), (0.0, 1.0)):
        _at(session, line, "glVertex2f", x, y)
    _at(session, line, "glEnd")


def test_blend_func_passes_until_blending_is_on_at_a_draw():
    session = Session()
    _at(session, 3, "glBlendFunc", GL["GL_SRC_ALPHA"], GL["GL_ONE"])
    _triangle(session, 4)
    warned = [entry for entry in session.context.log if entry.text.startswith("glBlendFunc(GL_SRC_ALPHA")]
    assert [entry.position.line for entry in warned] == [3]
    _at(session, 5, "glEnable", GL["GL_BLEND"])
    with pytest.raises(NotModelledError) as caught:
        _triangle(session, 6)
    assert str(caught.value) == ("scene.c:3:5: glBlendFunc(GL_SRC_ALPHA, GL_ONE) changes the "
                                 "GL_TRIANGLES drawn at scene.c:6:5 (GL_BLEND enabled at scene.c:5:5): "
                                 "blending with these factors is not modelled")
    # GL's own factors blend nothing away
    _at(session, 7, "glBlendFunc", GL["GL_ONE"], GL["GL_ZERO"])
    _triangle(session, 8)


def _square(session: Session, line: int, x: float, y: float, size: float = 0.2) -> None:
    _at(session, line, "glRectf", x, y, x + size, y + size)


def test_the_modelled_blend_factors_mark_single_layers_and_refuse_overlap_and_opaque_after():
    session = Session()
    session.gl.viewport = (0, 0, 100, 100)
    _at(session, 2, "glEnable", GL["GL_BLEND"])
    _at(session, 3, "glBlendFunc", GL["GL_SRC_ALPHA"], GL["GL_ONE_MINUS_SRC_ALPHA"])
    assert not [entry for entry in session.context.log if entry.text.startswith("glBlendFunc")]  # modelled
    _square(session, 4, -0.9, -0.9)
    _at(session, 5, "glBlendFunc", GL["GL_ONE"], GL["GL_ONE"])
    _square(session, 6, 0.5, 0.5)                     # beside the first: one layer everywhere
    assert [p.blend for p in session.gl.state.primitives] == ["ALPHA", "ADD"]
    with pytest.raises(NotModelledError, match=r"^scene\.c:5:5: glBlendFunc\(GL_ONE, GL_ONE\) changes the "
                                               r"GL_QUADS drawn at scene\.c:7:5 \(GL_BLEND enabled at scene\.c:2:5\): "
                                               r"blending over blended fragments \(window pixel \d+, \d+ is covered "
                                               r"twice\) is not modelled$"):
        _square(session, 7, 0.6, 0.6)
    session = Session()
    _at(session, 2, "glEnable", GL["GL_BLEND"])
    _at(session, 3, "glBlendFunc", GL["GL_ONE"], GL["GL_ONE"])
    _square(session, 4, -0.9, -0.9)
    _at(session, 5, "glDisable", GL["GL_BLEND"])
    with pytest.raises(NotModelledError, match=r"^scene\.c:3:5: glBlendFunc\(GL_ONE, GL_ONE\) changes the "
                                               r"GL_QUADS drawn at scene\.c:6:5: drawing without blending after "
                                               r"blended geometry \(the GL_QUADS drawn at scene\.c:4:5\) is not "
                                               r"modelled$"):
        _square(session, 6, 0.5, 0.5)
    with pytest.raises(NotModelledError, match="changes the GL_LINES drawn at scene.c:8:5 .*: blending lines"):
        _at(session, 7, "glEnable", GL["GL_BLEND"])
        _triangle(session, 8, GL_LINES)


def test_a_culled_blended_sphere_is_one_layer_and_an_unculled_one_two():
    from legacy_gl.addon.script.libraries.shapes import glut_solids
    for cull, refused in ((True, False), (False, True)):
        session = Session()
        session.gl.viewport = (0, 0, 80, 80)
        _at(session, 2, "glEnable", GL["GL_BLEND"])
        _at(session, 3, "glBlendFunc", GL["GL_SRC_ALPHA"], GL["GL_ONE_MINUS_SRC_ALPHA"])
        if cull:
            _at(session, 4, "glEnable", GL["GL_CULL_FACE"])
        session.context.position = SourcePosition("scene.c", 5, 5)
        if refused:
            with pytest.raises(NotModelledError, match="covered twice"):
                glut_solids.solid_sphere(session.gl.state, 0.5, 16, 12)
        else:
            glut_solids.solid_sphere(session.gl.state, 0.5, 16, 12)
            assert {p.blend for p in session.gl.state.primitives} == {"ALPHA"}


def test_depth_func_greater_passes_with_the_depth_test_off_and_stops_the_first_depth_tested_draw():
    session = Session()
    _at(session, 3, "glDepthFunc", GL["GL_GREATER"])
    _triangle(session, 4)
    _at(session, 5, "glEnable", GL["GL_DEPTH_TEST"])
    with pytest.raises(NotModelledError, match=r"^scene\.c:3:5: glDepthFunc\(GL_GREATER\) changes the GL_TRIANGLES "
                                               r"drawn at scene\.c:6:5 \(GL_DEPTH_TEST enabled at scene\.c:5:5\)"):
        _triangle(session, 6)
    _at(session, 7, "glDepthFunc", GL["GL_LESS"])  # GL_LESS is what the import models
    _triangle(session, 8)


def test_state_restored_by_glpopattrib_no_longer_counts():
    session = Session()
    _at(session, 2, "glPushAttrib", GL["GL_ENABLE_BIT"] | GL["GL_COLOR_BUFFER_BIT"])
    _at(session, 3, "glEnable", GL["GL_BLEND"])
    _at(session, 4, "glBlendFunc", GL["GL_ONE"], GL["GL_ONE"])
    _at(session, 5, "glPopAttrib")
    _triangle(session, 6)
    _at(session, 7, "glEnable", GL["GL_BLEND"])
    _triangle(session, 8)  # the popped glBlendFunc is gone: GL's factors again
    assert session.call("glIsEnabled", GL["GL_BLEND"]) == 1


def test_state_set_in_a_display_list_is_named_where_the_list_sets_it():
    session = Session()
    _at(session, 2, "glNewList", 1, GL["GL_COMPILE"])
    _at(session, 3, "glEnable", GL["GL_LINE_SMOOTH"])
    _at(session, 4, "glEndList")
    _triangle(session, 5, GL_LINES)  # compiled, not executed: no antialiasing yet
    _at(session, 6, "glCallList", 1)
    with pytest.raises(NotModelledError, match=r"^scene\.c:3:5: glEnable\(GL_LINE_SMOOTH\) changes the GL_LINES "
                                               r"drawn at scene\.c:7:5: line antialiasing is not modelled$"):
        _triangle(session, 7, GL_LINES)


def test_stipple_changes_only_what_it_stipples():
    session = Session()
    _at(session, 2, "glEnable", GL["GL_LINE_STIPPLE"])
    _at(session, 3, "glLineStipple", 1, 0x0F0F)
    _triangle(session, 4)  # polygons are not line-stippled
    with pytest.raises(NotModelledError, match="changes the GL_LINES drawn at scene.c:5:5"):
        _triangle(session, 5, GL_LINES)
    session = Session()
    _at(session, 2, "glEnable", GL["GL_POLYGON_STIPPLE"])
    _triangle(session, 3)  # GL's pattern is solid
    _at(session, 4, "glPolygonStipple", [0x0F] * 128)
    assert _at(session, 5, "glGetPolygonStipple", [0] * 128) is None
    _triangle(session, 6, GL_LINES)
    with pytest.raises(NotModelledError, match="glPolygonStipple changes the GL_TRIANGLES"):
        _triangle(session, 7)


def test_a_polygon_mode_changes_nothing_while_every_polygon_is_culled():
    session = Session()
    _at(session, 2, "glPolygonMode", GL["GL_FRONT_AND_BACK"], GL["GL_LINE"])
    assert "wireframe" in session.context.log[-1].text
    _at(session, 3, "glEnable", GL["GL_CULL_FACE"])
    _at(session, 4, "glCullFace", GL["GL_FRONT_AND_BACK"])
    _triangle(session, 5)
    _at(session, 6, "glDisable", GL["GL_CULL_FACE"])
    with pytest.raises(NotModelledError, match="drawing polygons as outlines or points is not modelled"):
        _triangle(session, 7)


def test_get_polygon_stipple_answers_the_pattern():
    session = Session()
    answer = ArrayPointer([0] * 128)
    session.functions["glGetPolygonStipple"](answer)
    assert answer.values == [0xFF] * 128
    session.functions["glPolygonStipple"](ArrayPointer(list(range(128))))
    session.functions["glGetPolygonStipple"](answer)
    assert answer.values == list(range(128))


def test_approximating_warns_once_per_setting_and_keeps_the_draws():
    context = ScriptContext()
    gl = GLLibrary(context, approximate=True)
    session = Session()
    session.context, session.gl = context, gl
    session.functions = {**session.functions, **gl.functions}
    _at(session, 2, "glEnable", GL["GL_LINE_SMOOTH"])
    for line in (3, 4, 4):
        _triangle(session, line, GL_LINES)
    assert len(gl.state.primitives) == 3
    approximated = [entry for entry in context.log if "(approximating)" in entry.text]
    assert [(str(entry.position), entry.text) for entry in approximated] == [
        ("scene.c:2:5", "glEnable(GL_LINE_SMOOTH) changes the GL_LINES drawn at scene.c:3:5: line antialiasing is "
                        "not modelled; drawn without it (approximating)")]


def test_glclear_after_a_draw_is_refused_and_the_frame_takes_its_clear_colour():
    session = Session()
    frames = session.frames([("glClearColor", 0.5, 0.25, 0.0, 1.0), ("glClear", GL["GL_COLOR_BUFFER_BIT"]),
                             ("glClearColor", 0.0, 0.0, 1.0, 1.0)])
    assert frames[-1].clear_color == (0.5, 0.25, 0.0, 1.0)  # not the colour set after the clear
    session = Session()
    _triangle(session, 2)
    with pytest.raises(NotModelledError, match=r"^scene\.c:3:5: glClear\(GL_COLOR_BUFFER_BIT\) changes the frame "
                                               r"drawn since scene\.c:2:5"):
        _at(session, 3, "glClear", GL["GL_COLOR_BUFFER_BIT"])
    _at(session, 4, "glClear", GL["GL_DEPTH_BUFFER_BIT"])  # nothing was depth-tested


def test_render_mode_render_passes_and_selection_is_refused_even_approximating():
    session = Session()
    assert session.call("glRenderMode", GL["GL_RENDER"]) == 0
    with pytest.raises(NotModelledError, match=r"glRenderMode\(GL_SELECT\): selection mode"):
        session.call("glRenderMode", GL["GL_SELECT"])
    approximating = GLLibrary(ScriptContext(), approximate=True)
    with pytest.raises(NotModelledError) as caught:
        approximating.functions["glRenderMode"](GL["GL_SELECT"])
    assert not caught.value.approximable


def test_an_empty_bitmap_only_moves_the_raster_position():
    session = Session()
    assert session.call("glBitmap", 0, 0, 0.0, 0.0, 4.0, 4.0, None) is None
    assert session.context.log[-1].text.startswith("glBitmap ignored: a 0x0 bitmap draws nothing")
    with pytest.raises(NotModelledError, match="glBitmap: drawing at the raster position is not modelled"):
        session.call("glBitmap", 8, 8, 0.0, 0.0, 0.0, 0.0, ArrayPointer([0] * 8))


def test_enabling_an_unmodelled_capability_warns_where_it_is_enabled():
    session = Session()
    _at(session, 2, "glEnable", GL["GL_DITHER"])  # on already: nothing to say
    _at(session, 3, "glEnable", GL["GL_LINE_STIPPLE"])
    assert [(str(e.position), e.text) for e in session.context.log] == [
        ("scene.c:3:5", "glEnable(GL_LINE_STIPPLE) ignored: stippling is not modelled; a draw it would change "
                        "is refused")]


def test_invalid_arguments_are_gl_errors_as_in_gl():
    session = Session()
    session.call("glBlendFunc", 0x1234, GL["GL_ONE"])
    session.call("glDepthFunc", 7)
    session.call("glLineWidth", 0.0)
    assert [error.function for error in session.gl.state.errors] == ["glBlendFunc", "glDepthFunc", "glLineWidth"]
    _triangle(session, 2)  # and they set nothing


# ---- against Mesa, one program per display mode --------------------------------------------

@pytest.fixture(scope="module")
def programs(tmp_path_factory):
    return write_programs(tmp_path_factory.mktemp("unmodelled"))


def test_mesa_draws_the_harmless_cases_unchanged_and_the_refused_ones_differently(programs):
    from legacy_gl.addon.reference.harness import render_reference
    checked = 0
    for program in programs:
        frames = {case.name: render_reference(program.path, keys=program.keys(case)).astype(int)
                  for case in program.cases if case.mesa or any(c.baseline == case.name for c in program.cases)}
        for case in program.cases:
            if case.mesa is None:
                continue
            changed = int((np.abs(frames[case.name] - frames[case.baseline]).max(axis=2) > 0).sum())
            assert (changed == 0) == (case.mesa == "same"), f"{case.name}: {changed} pixels changed"
            assert bool(case.refused) == (case.mesa == "differs"), case.name
            checked += 1
    assert checked > 50


def test_each_refused_feature_stops_the_import_at_its_position_and_the_harmless_ones_pass(programs):
    from legacy_gl.addon.script.importer import import_script
    for program in programs:
        base = len(import_script(program.path, keys=program.keys(program.cases[0])).frame.primitives)
        for case in program.cases:
            keys = program.keys(case)
            if not case.refused:
                import_script(program.path, keys=keys)
                continue
            with pytest.raises(NotModelledError) as caught:
                import_script(program.path, keys=keys)
            message = str(caught.value)
            assert message.startswith(f"{program.position_of(case, case.refused)}: {case.refused}"), message
            assert message.endswith("is not modelled"), message
            if case.draw:
                assert f"drawn at {program.path}:{program.draw_lines[case.draw]}:5" in message, message
            if not case.approximable:
                with pytest.raises(NotModelledError):
                    import_script(program.path, keys=keys, approximate=True)
                continue
            result = import_script(program.path, keys=keys, approximate=True)
            warned = [entry.text for entry in result.warnings() if entry.text.endswith("(approximating)")]
            assert warned and warned[0].startswith(caught.value.message.split(":")[0]), (case.name, warned)
            assert len(result.frame.primitives) == base + case.code.count("glRectf"), case.name


def test_glenable_accepts_what_mesa_s_accepts(tmp_path):
    """Every gl.h constant Mesa's glEnable takes is a classified capability, and ours takes it (or
    refuses it as not modelled); what Mesa answers GL_INVALID_ENUM ours does too."""
    from legacy_gl.addon.reference.harness import render_reference
    text = (ROOT / "addon/script/headers/GL/gl.h").read_text()
    constants = dict(re.findall(r"^#define\s+(GL_\w+)\s+(0x[0-9A-Fa-f]+)\s*$", text, re.M))
    values = sorted({int(value, 16) for value in constants.values()})
    accepted_file = tmp_path / "accepted.txt"
    probe = tmp_path / "enables.c"
    probe.write_text("#include <GL/glut.h>\n#include <stdio.h>\nstatic void display(void)\n{\n"
                     f"    FILE *out = fopen(\"{accepted_file}\", \"w\");\n    GLenum e;\n"
                     + "".join(f"    glGetError(); glEnable({v:#x}); e = glGetError(); glDisable({v:#x}); glGetError();"
                               f" if (e == GL_NO_ERROR) fprintf(out, \"%d\\n\", {v});\n" for v in values)
                     + "    fclose(out);\n    glFlush();\n}\nint main(int argc, char **argv)\n{\n"
                       "    glutInit(&argc, argv);\n    glutCreateWindow(\"enables\");\n"
                       "    glutDisplayFunc(display);\n    glutMainLoop();\n    return 0;\n}\n")
    render_reference(probe)
    mesa = {int(line) for line in accepted_file.read_text().split()}
    ours = set()
    for value in values:
        session = Session()
        try:
            session.call("glEnable", value)
        except NotModelledError:
            ours.add(value)
            continue
        if not session.gl.state.errors:
            ours.add(value)
    assert len(mesa) > 70 and ours == mesa
    classified = set(gl_classification.capabilities()) | {header_constant("gl.h", "GL_LIGHT0") + i for i in range(8)}
    assert mesa <= classified


# ---- the import command ----------------------------------------------------------------------

@pytest.mark.parametrize("name", ["blending", "fog from glFogCoord", "line stipple", "polygon stipple", "bitmap",
                                  "glDepthFunc(GL_GREATER) with the depth test", "stencil test with a stencil buffer"])
def test_the_import_command_exits_2_at_a_refused_feature_with_its_position(programs, name):
    program = next(p for p in programs if any(c.name == name for c in p.cases))
    case = program.case(name)
    result = legacygl("import", str(program.path), "--keys", program.keys(case))
    assert result.returncode == 2, result.stdout + result.stderr
    first, hint = result.stderr.splitlines()[:2]
    assert first.startswith(f"legacygl import: {program.position_of(case, case.refused)}: {case.refused}")
    assert first.endswith("is not modelled") and "--approximate" in hint
    approximated = legacygl("import", str(program.path), "--keys", program.keys(case), "--approximate")
    assert approximated.returncode == 0, approximated.stderr
    assert any(line.startswith(f"legacygl import: warning: {program.position_of(case, case.refused)}: ")
               and line.endswith("(approximating)") for line in approximated.stderr.splitlines())
    assert "triangles in all: 1" in approximated.stdout


def test_the_import_command_passes_harmless_state_with_its_warnings_on_stderr(programs):
    program = programs[0]
    for name in ("glBlendFunc with blending off", "glDepthFunc(GL_GREATER) with the depth test off"):
        case = program.case(name)
        result = legacygl("import", str(program.path), "--keys", program.keys(case))
        assert result.returncode == 0, result.stderr
        call = case.code.split("(")[0]
        assert f"legacygl import: warning: {program.position_of(case, call)}: {call}(" in result.stderr
        assert "warning" not in result.stdout

