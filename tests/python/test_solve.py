"""Mechanism.solve: the same boxes as the solver binary, every set, its options and errors."""

import os
import subprocess

import numpy as np
import pytest

import singc
from conftest import output


def solver_csv(args, name):
    """The 3-slider's solver binary run as a user would, its CSV read back."""
    path = output(name)
    subprocess.run([os.environ["SINGC_THREE_SLIDER_SOLVER"], *args, "--out", path], check=True,
                   capture_output=True)
    return singc.read_result(path)


@pytest.mark.parametrize("set", ["all", "RPM", "cspace"])
def test_solve_gives_the_solver_binarys_boxes(three_slider, set):
    sigma = 0.005 if set != "cspace" else 0.2
    binary = solver_csv([set, "--sigma", str(sigma), "--threads", "1"], f"binary_{set}.csv")
    python = three_slider.solve(set, sigma=sigma, threads=1)
    assert python.names == binary.names == ["yA", "yB", "xC"]
    assert python.types == binary.types
    # The CSV holds the shortest text that reads back as each number: equal to the bit.
    np.testing.assert_array_equal(python.lo, binary.lo)
    np.testing.assert_array_equal(python.hi, binary.hi)
    assert python.complete
    assert python.summary["boxes"] == len(python) > 0


def test_aspects_are_the_binarys_regions(three_slider):
    binary = solver_csv(["aspects", "--sigma", "0.02", "--threads", "1"], "binary_aspects.csv")
    python = three_slider.solve("aspects", sigma=0.02, threads=1)
    assert python.types == binary.types
    np.testing.assert_array_equal(python.lo, binary.lo)
    assert list(python.component) == list(binary.component)
    assert {c for c in python.component if c >= 0} == set(range(max(python.component) + 1))
    with pytest.raises(ValueError, match="not a singularity set"):
        three_slider.solve("aspects", aspects_of="cspace")
    with pytest.raises(ValueError, match="applies to the set 'aspects' only"):
        three_slider.solve("RI", aspects_of="forward")


def test_certify_flags_the_binarys_boxes(three_slider):
    binary = solver_csv(["cspace", "--sigma", "0.05", "--certify", "--threads", "1"],
                        "binary_certified.csv")
    python = three_slider.solve("cspace", sigma=0.05, threads=1, certify=True)
    np.testing.assert_array_equal(python.lo, binary.lo)
    assert list(python.certified) == list(binary.certified)
    assert python.certified.sum() > 0.8 * len(python)
    with pytest.raises(ValueError, match="certify applies to the search of one set"):
        three_slider.solve("all", certify=True)


def test_certified_sigma_keeps_proven_boxes_whole(three_slider):
    binary = solver_csv(["cspace", "--sigma", "0.005", "--certified-sigma", "0.1", "--threads",
                         "1"], "binary_certified_sigma.csv")
    python = three_slider.solve("cspace", sigma=0.005, threads=1, certified_sigma=0.1)
    np.testing.assert_array_equal(python.lo, binary.lo)
    assert list(python.certified) == list(binary.certified)
    fine = three_slider.solve("cspace", sigma=0.005, threads=1)
    assert 4 * len(python) < len(fine)
    wide = (python.hi - python.lo)[:, :3].max(axis=1) >= 0.005
    assert wide.sum() > 10 and python.certified[wide].all()
    with pytest.raises(ValueError, match="certified_sigma must be at least sigma"):
        three_slider.solve("cspace", sigma=0.1, certified_sigma=0.05)


def test_all_labels_each_box_with_its_types(three_slider):
    r = three_slider.solve("all", sigma=0.005)
    assert len(r) == 6
    assert all(t[0] in ("forward", "inverse") for t in r.types)
    assert sum("IIM" in t for t in r.types) == 2


def test_params_and_fix_move_the_run(three_slider):
    r = three_slider.solve("cspace", sigma=0.2, params={"L2": 0.8}, fix={"xC": 0.3})
    assert r.parameters == {"L1": 1.0, "L2": 0.8}
    assert r.fixed == {"xC": 0.3}
    x = r.column("xC")
    # Pinned, up to the outward rounding of the box's sides.
    np.testing.assert_allclose(r.lo[:, x], 0.3, atol=1e-12)
    np.testing.assert_allclose(r.hi[:, x], 0.3, atol=1e-12)


def test_a_time_limit_gives_an_incomplete_result(planar_2dof):
    r = planar_2dof.solve("cspace", sigma=0.01, time_limit=0.2)
    assert not r.complete
    assert r.summary["seconds"] < 5
    assert 0 < r.summary["explored"] < 1  # the share of the search space it covers


def test_progress_goes_to_a_callable_as_the_solvers_json_lines(planar_2dof):
    reports = []
    r = planar_2dof.solve("RI", sigma=0.05, threads=2, progress=reports.append)
    assert r.complete and r.summary["explored"] == 1.0
    assert len(reports) >= 2  # at least one while it ran (every 0.5 s) and the last
    keys = {"phase", "seconds", "explored", "solution_boxes", "boxes_processed", "open",
            "seconds_left"}
    assert all(set(p) == keys for p in reports)
    shares = [p["explored"] for p in reports]
    assert shares == sorted(shares) and shares[-1] == 1.0
    assert reports[-1]["solution_boxes"] == len(r)
    assert reports[-1]["seconds_left"] == 0.0


def test_a_failing_progress_callable_stops_the_search_with_its_error(planar_2dof):
    def refuse(report):
        raise RuntimeError("enough")
    with pytest.raises(RuntimeError, match="enough"):
        planar_2dof.solve("cspace", sigma=0.01, progress=refuse)
    with pytest.raises(TypeError, match="progress must be True, False or a callable"):
        planar_2dof.solve("cspace", sigma=0.5, progress="yes")


def test_bad_options_are_value_errors(three_slider):
    with pytest.raises(ValueError, match=r"unknown set 'nope' \(sets: cspace, "):
        three_slider.solve("nope")
    with pytest.raises(ValueError, match="sigma must be positive"):
        three_slider.solve("cspace", sigma=0)
    with pytest.raises(ValueError, match="no parameter 'L9'"):
        three_slider.solve("cspace", params={"L9": 1})
    with pytest.raises(ValueError, match="no quantity 'zz'"):
        three_slider.solve("cspace", fix={"zz": 1})


def test_a_redundant_arm_says_which_sets_apply():
    from conftest import example
    arm = singc.compile(example("arm3R"))
    with pytest.raises(ValueError, match="what applies is cspace, workspace"):
        arm.solve("forward")


def test_clearance_is_the_binarys_interval():
    from conftest import example
    arm = singc.compile(example("arm2R"))
    at = {"upper": 0.3, "fore": 1.0}
    # Over both link angles: the elbow (fore - upper = 0.7) is 0.7 / sqrt(2) from the stretched
    # arm, the nearest singularity (the folded one is farther).
    result = arm.clearance(at, over=["upper", "fore"], sigma=0.01)
    assert result["lower"] <= 0.7 / np.sqrt(2) <= result["upper"]
    assert result["upper"] - result["lower"] <= 0.01
    assert result["over"] == ["upper", "fore"]
    nearest = result["nearest"]
    assert abs(np.sin(nearest["fore"] - nearest["upper"])) < 1e-6
    binary = subprocess.run([os.environ["SINGC_ARM2R_SOLVER"], "clearance", "--sigma", "0.01",
                             "--at", "upper=0.3,fore=1", "--over", "upper,fore",
                             "--format", "json"], check=True, capture_output=True, text=True)
    import json
    assert json.loads(binary.stdout)["lower"] == result["lower"]
    with pytest.raises(ValueError, match="not a free quantity"):
        arm.clearance(at, over=["E.x"])


def test_path_keeps_the_elbow_on_one_side_and_matches_the_binary():
    from conftest import example
    arm = singc.compile(example("arm2R"))
    result = arm.path({"upper": 0, "fore": 1}, {"upper": 3, "fore": -1}, sigma=0.05)
    assert result["outcome"] == "found"
    w = result["waypoints"]
    names = result["names"]
    upper, fore = w[:, names.index("upper")], w[:, names.index("fore")]
    # The elbow's side, by hand: sin(fore - upper) > 0 all along, the ends as given.
    assert (np.sin(fore - upper) > 0).all()
    assert upper[0] == 0 and abs(np.sin(fore[-1] + 1)) < 1e-12
    assert (np.abs(np.diff(w, axis=0)) <= 0.05).all()
    binary = subprocess.run([os.environ["SINGC_ARM2R_SOLVER"], "path", "--sigma", "0.05",
                             "--from", "upper=0,fore=1", "--to", "upper=3,fore=-1"],
                            check=True, capture_output=True, text=True)
    rows = [line.split(",") for line in binary.stdout.strip().splitlines()]
    assert rows[0] == names
    assert np.allclose(np.array(rows[1:], dtype=float), w, rtol=0, atol=1e-15)
    apart = arm.path({"upper": 0, "fore": 1}, {"upper": 3, "fore": 2.5}, sigma=0.05)
    assert apart["outcome"] == "apart" and apart["proven_apart"]
    with pytest.raises(ValueError, match="configurations have these values"):
        arm.path({"E.x": 1, "E.y": 1}, {"upper": 3, "fore": -1})


def test_ik_gives_both_elbows_of_a_pose_each_in_its_own_aspect():
    from conftest import example
    arm = singc.compile(example("arm2R"))
    upper, fore = 0.4, 1.3
    pose = {"E.x": 2 * np.cos(upper) + np.cos(fore), "E.y": 2 * np.sin(upper) + np.sin(fore)}
    result = arm.ik(pose, sigma=0.05)
    assert result["proven"], result["reason"]
    solutions = result["solutions"]
    assert len(solutions) == 2
    # By hand: the law of cosines gives the elbow's angle fore - upper = +-0.9.
    elbows = []
    for s in solutions:
        u, f = s["configuration"]["upper"], s["configuration"]["fore"]
        assert abs(2 * np.cos(u) + np.cos(f) - pose["E.x"]) < 1e-9
        assert abs(2 * np.sin(u) + np.sin(f) - pose["E.y"]) < 1e-9
        elbows.append(np.remainder(f - u + np.pi, 2 * np.pi) - np.pi)
        assert s["certified"] and s["aspect"] >= 0
    assert np.allclose(sorted(elbows), [-0.9, 0.9], atol=1e-9)
    assert solutions[0]["aspect"] != solutions[1]["aspect"]
    with pytest.raises(ValueError, match="E.y is missing"):
        arm.ik({"E.x": 1})


def test_cuspidal_finds_no_witness_on_the_2r_arm():
    from conftest import example
    arm = singc.compile(example("arm2R"))
    result = arm.cuspidal(poses=50, seed=3, sigma=0.05)
    assert not result["cuspidal"] and result["complete"]
    assert result["poses_tried"] == 50 and result["path"].shape == (0, len(result["names"]))


def _turn(axis, point, angle):
    """The rigid motion turning by `angle` about `axis` through `point`, as a 4x4 matrix."""
    k = np.asarray(axis, dtype=float)
    cross = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    rotation = np.eye(3) + np.sin(angle) * cross + (1 - np.cos(angle)) * cross @ cross
    motion = np.eye(4)
    motion[:3, :3] = rotation
    motion[:3, 3] = np.asarray(point, dtype=float) - rotation @ np.asarray(point, dtype=float)
    return motion


def test_cuspidal_on_a_6r_arm_takes_its_tool_frame_as_the_pose():
    path = os.path.join(os.path.dirname(__file__), "..", "end_to_end", "mechanisms",
                        "wenger_6r.sym")
    with pytest.raises(ValueError, match="frames"):
        singc.compile(path, frames="both")
    arm = singc.compile(path, frames="variables")
    result = arm.cuspidal(poses=20)
    assert result["cuspidal"], result
    # The tool's motion from its joints' axes at home (wenger_6r.sym), computed here.
    joints = [((0, 0, 1), (0, 0, 0)), ((0, 1, 0), (1, 0, 0)), ((0, 0, 1), (3, 1, 0)),
              ((1, 0, 0), (4.5, 1, 0)), ((0, 0, 1), (4.5, 1, 0)), ((0, 1, 0), (4.5, 1, 0))]
    pose = np.eye(4)
    for i in range(3):
        for j in range(3):
            pose[i, j] = result["pose"][f"l6.r{i + 1}{j + 1}"]
        pose[i, 3] = result["pose"]["l6." + "xyz"[i]]
    for configuration in result["configurations"]:
        motion = np.eye(4)
        for k, (axis, point) in enumerate(joints):
            motion = motion @ _turn(axis, point, configuration[f"q{k + 1}"])
        assert np.abs(motion - pose).max() < 1e-8


def test_cuspidal_on_wengers_3r_reports_its_cusp_points():
    path = os.path.join(os.path.dirname(__file__), "..", "end_to_end", "mechanisms",
                        "wenger_3r.sym")
    arm = singc.compile(path)
    assert "cusp" in arm.sets
    result = arm.cuspidal(poses=5, sigma=0.1)
    cusp = result["cusp_points"]
    assert cusp["complete"] and len(cusp["boxes"]) == 4
    # Each box meets det J = 0 at q1 = 0: the Jacobian from the joints' axes (wenger_3r.sym),
    # computed here, changes sign across the box or nearly vanishes in it.
    joints = [((0, 0, 1), (0, 0, 0)), ((0, 1, 0), (1, 0, 0)), ((0, 0, 1), (3, 1, 0))]
    tip = np.array([4.5, 1, 0, 1])

    def det_j(q):
        motions, motion = [], np.eye(4)
        for (axis, point), angle in zip(joints, q):
            motions.append(motion)
            motion = motion @ _turn(axis, point, angle)
        end = (motion @ tip)[:3]
        columns = [np.cross(m[:3, :3] @ axis, end - (m @ np.append(point, 1))[:3])
                   for m, (axis, point) in zip(motions, joints)]
        return np.linalg.det(np.array(columns).T)

    for box in cusp["boxes"]:
        assert box["q1"][0] <= 0 <= box["q1"][1]
        corners = [det_j((0, q2, q3)) for q2 in box["q2"] for q3 in box["q3"]]
        assert min(corners) <= 1e-6 and max(corners) >= -1e-6, (box, corners)
