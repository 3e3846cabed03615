"""Shared fixtures: one Mesa replay process for the whole session."""
from __future__ import annotations

import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT / "tests") not in sys.path:
    sys.path.insert(0, str(ROOT / "tests"))


@pytest.fixture(scope="session")
def mesa():
    from legacy_gl.addon.reference.feedback import MesaReplay
    with MesaReplay() as replay:
        yield replay


# What each test needs, for ``-m`` selection (markers in pyproject.toml). A test that asks for
# the ``mesa`` fixture needs Mesa; the rest is listed here by module, or by test where a module
# mixes kinds. ``slow``: several seconds or more on its own, measured on the suite's own runs.
MODULE_MARKERS = {
    "test_blender_parity": ("blender", "mesa", "slow"),
    "test_blender_scene": ("blender",),
    "test_mesh_writing": ("blender",),
    "test_shared_points": ("blender",),
    "test_event_animation": ("blender", "mesa", "slow"),
    "test_extension_package": ("blender", "slow"),
    "test_nodes": ("blender",),
    "test_graph_backend": ("blender",),
    "test_import_operator": ("blender",),
    "test_conversions": ("blender", "mesa", "slow"),
    "test_blender_files": ("blender", "mesa", "slow"),
    "test_blender_lights": ("blender", "mesa"),
    "test_terminator": ("mesa",),
    "test_terminator_render": ("blender", "mesa", "slow"),
    "test_light_plan": (),  # neither bpy nor Mesa
    "test_fast_paths": (),  # neither bpy nor Mesa (the bench's scene generator, no GL)
    "test_render_command": ("blender", "mesa", "slow"),
    "test_cli_import": ("mesa",),
    "test_classification": ("mesa",),
    "test_color_material": ("mesa",),
    "test_import_vs_mesa": ("mesa",),
    "test_phong_reference": ("mesa",),
    "test_reference": ("mesa",),
    "test_evaluators": ("mesa",),
    "test_tessellator": (),  # neither bpy nor Mesa
    "test_libtess_stream": ("mesa",),  # Mesa's libGLU through a C program of ours (gcc), no GL context
    "test_script_gl": ("mesa",),
    "test_script_language": ("mesa",),  # compiled with gcc, the reference's compiler
    "test_shapes": ("mesa",),
    "test_triangulate": ("mesa",),
    "test_vertex_arrays": ("mesa",),
    "test_lighting_random": ("mesa",),
    "test_material_sheet": ("blender", "mesa", "slow"),
    "test_obj_assets": ("blender", "mesa", "slow"),
    "test_table_operators": ("blender", "slow"),
    "test_table_readers": (),
    "test_table_header_gcc": ("mesa",),  # against gcc, the reference's compiler
    "test_usd": (),  # usd-core only; the one test against Mesa asks for the mesa fixture
    "test_usd_blender": ("blender", "mesa", "slow"),
    "test_usd_assets": ("slow",),
    "test_bench": ("blender", "mesa", "slow"),
    "test_fog_blend": (),
    "test_line_facing": ("blender", "mesa"),  # the winding test needs neither; the rest do
    "test_draw_order_interpolation": (),  # neither bpy nor Mesa
    "test_coincident": ("mesa",),
    "test_render_settings_eevee": ("blender", "slow"),
}
SLOW_TESTS = {
    ("test_libtess_stream", "test_many_random_polygons_give_libglu_s_stream_exactly"),
    ("test_lighting_random", "test_random_states_match_mesa"),
    ("test_lighting_random", "test_agreement_report_detects_a_wrong_core"),
    ("test_script_fuzz", "test_fuzz_mutated_examples"),
    ("test_shapes", "test_odd_shape_arguments_import_or_fail_with_a_script_error"),
    ("test_import_vs_mesa", "test_scene_description_matches_mesa_triangles"),
    ("test_import_vs_mesa", "test_imported_frame_matches_mesa_feedback"),
    ("test_script_gl", "test_random_well_typed_calls_never_escape_as_other_exceptions"),
    ("test_hard_cases", "test_all_eight_lights_of_mixed_kinds"),
    ("test_script_hostile", "test_macro_bomb_is_stopped"),
    ("test_classification", "test_mesa_draws_the_harmless_cases_unchanged_and_the_refused_ones_differently"),
    ("test_classification", "test_each_refused_feature_stops_the_import_at_its_position_and_the_harmless_ones_pass"),
    ("test_classification", "test_glenable_accepts_what_mesa_s_accepts"),
    ("test_classification", "test_the_import_command_exits_2_at_a_refused_feature_with_its_position"),
    ("test_vertex_arrays", "test_quads_are_recorded_as_llvmpipe_rasterises_them"),
    ("test_blender_lights", "test_blender_s_own_lighting_changes_no_pixel"),
    ("test_blender_lights", "test_live_edits_render_what_mesa_draws_with_the_edited_value"),
    ("test_line_facing", "test_phong_lines_take_the_front_material_as_the_reference_does"),
}


def pytest_collection_modifyitems(items):
    for item in items:
        module = item.path.stem
        names = set(MODULE_MARKERS.get(module, ()))
        if "mesa" in getattr(item, "fixturenames", ()):
            names.add("mesa")
        if (module, item.originalname) in SLOW_TESTS:
            names.add("slow")
        for name in sorted(names):
            item.add_marker(name)
