"""singc.compile: a mechanism's sets, parameters, quantities and equations; its errors."""

import pytest

import singc
from conftest import example, output


def test_a_mechanism_lists_its_sets_parameters_and_quantities(three_slider):
    assert three_slider.name == "three_slider"
    assert three_slider.sets == ["cspace", "forward", "inverse", "RI", "RO", "II", "IO", "RPM",
                                 "IIM", "workspace", "all", "aspects"]
    assert three_slider.parameters == {"L1": 1.0, "L2": 1.0}
    q = three_slider.quantities
    assert list(q) == ["yA", "yB", "xC"]
    assert q["yA"]["kind"] == "coordinate"
    assert q["yA"]["range"] == (-2.0, 2.0)
    assert {v["role"] for v in q.values()} == {"input", "output", "passive"}


def test_equations_are_the_emit_equations_text(three_slider):
    text = three_slider.equations()
    assert text.startswith("mechanism three_slider")
    assert "system RPM:" in text


def test_a_redundant_arm_has_cspace_and_workspace():
    assert singc.compile(example("arm3R")).sets == ["cspace", "workspace"]


def test_a_slice_fixes_a_quantity():
    m = singc.compile(example("three_slider"), fix={"xC": 0.3})
    assert "xC" not in m.quantities
    assert m.parameters["xC"] == 0.3


def test_a_compile_error_carries_its_location():
    path = output("bad.sym")
    with open(path, "w") as f:
        f.write("mechanism m\ncoordinate x in [-1, 1]\nconstraint x + = 1\n")
    with pytest.raises(singc.CompileError) as e:
        singc.compile(path)
    assert (e.value.file, e.value.line, e.value.column) == (path, 3, 16)
    assert "expected" in e.value.message
    assert str(e.value).startswith(f"{path}:3:16: error: ")


def test_a_missing_file_is_a_compile_error():
    with pytest.raises(singc.CompileError) as e:
        singc.compile(output("no_such_file.sym"))
    assert e.value.line == 0


def test_a_bad_fix_is_a_value_error():
    with pytest.raises(ValueError, match="nope"):
        singc.compile(example("three_slider"), fix={"nope": 1})
    with pytest.raises(ValueError, match="'xC' is a coordinate; only angles take a deg suffix"):
        singc.compile(example("three_slider"), fix={"xC": "10deg"})


def test_a_urdf_robot_compiles_with_its_chain():
    import os
    urdf = os.path.join(os.environ["SINGC_EXAMPLES_DIR"], "ur5e.urdf")
    m = singc.compile(urdf, tip="tool0", fix={"shoulder_pan": 0, "wrist_3": 0,
                                             "shoulder_lift": -1, "wrist_1": 0.3})
    assert list(m.quantities) == ["elbow", "wrist_2"]
    with pytest.raises(ValueError, match="needs tip=LINK"):
        singc.compile(urdf)
