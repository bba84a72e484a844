"""lego.retarget against retarget_motion on the same inputs: the same PA-MPJPE, J, IK statuses and
the same joint trajectory, torques and clearances to the bit (qpos.csv, tau.csv and collisions.csv
hold shortest round-trip numbers)."""
import os

import numpy as np
import pytest

import lego
from conftest import program, run, shared, source


def read_csv(path):
    with open(path) as f:
        header = f.readline().strip().split(",")
        rows = [[float(v) for v in line.strip().split(",")] for line in f]
    return header, np.array(rows)


def metrics(path):
    with open(path) as f:
        return dict(line.rstrip("\n").split("=", 1) for line in f)


def compare(result, design, out, motion_frames=None):
    """result (lego.RetargetRun) against the files retarget_motion wrote into out."""
    m = metrics(os.path.join(out, "metrics.txt"))
    g = lambda v: "%.6g" % v  # noqa: E731  (metrics.txt's format)
    assert m["pa_mpjpe_mm"] == g(result.pa_mpjpe_mm) and m["mpjpe_mm"] == g(result.mpjpe_mm)
    assert m["objective"] == g(result.objective) and int(m["n_tot"]) == result.n_tot == design.n_tot
    assert int(m["frames"]) == result.num_frames
    assert int(m["ik_converged"]) == sum(s == lego.IkStatus.converged for s in result.status)
    assert int(m["ik_unreachable"]) == sum(s == lego.IkStatus.unreachable for s in result.status)
    assert int(m["collision_frames"]) == result.collision_frames
    assert m["min_clearance_mm"] == g(result.min_clearance_mm) and m["peak_torque_Nm"] == g(result.peak_torque)
    names = design.model.joint_names
    header, qpos = read_csv(os.path.join(out, "qpos.csv"))
    order = [names.index(n) for n in header[1:]]
    reference = design.model.reference_configuration()
    assert qpos.shape == (result.num_frames, design.model.num_joints + 1)
    np.testing.assert_array_equal(qpos[:, 1:], result.joints[:, order] - reference[order])
    header, tau = read_csv(os.path.join(out, "tau.csv"))
    np.testing.assert_array_equal(tau[:, 1:], result.torques[:, order])
    _, clearance = read_csv(os.path.join(out, "collisions.csv"))
    np.testing.assert_array_equal(clearance[:, 1], result.clearance_mm)
    header, joints = read_csv(os.path.join(out, "joints.csv"))
    assert header[2:] == names
    np.testing.assert_allclose(joints[:, 2:], result.joints, rtol=1e-5, atol=1e-6)  # %.6g


def test_dataset_row_on_an_embedded_motion(work):
    out = os.path.join(work, "cli")
    run([program("retarget_motion"), "--dataset-row", "apollo", "--motion", "wave", "--out", out])
    design = lego.dataset_design("apollo")
    assert not design.in_metres and design.scale == 1
    result = lego.retarget(design, "wave")
    compare(result, design, out)
    assert result.joints.shape == (result.num_frames, design.model.num_joints) and result.joints.flags.c_contiguous
    assert result.robot_joi.shape == (result.num_frames, 6, 3) and result.targets.shape == (result.num_frames, 6, 3)
    # The same motion given as a loaded HumanMotion or UserMotion, the same score.
    assert lego.retarget(design, lego.load_motion("wave")).J.value == result.J.value
    assert lego.retarget(design, lego.load_user_motion("wave")).J.value == result.J.value
    # objective() of the design on the motion is the same J (one code path).
    assert lego.objective(design, "wave", collisions=True).value == result.J.value


def test_humanoid_avoiding_collisions(work):
    out = os.path.join(work, "cli")
    run([program("retarget_motion"), "--humanoid", "--motion", "swim", "--avoid-collisions", "--out", out])
    design = lego.Design(lego.humanoid(), "humanoid (test robot)")
    result = lego.retarget(lego.humanoid(), "swim", avoid_collisions=True)
    compare(result, design, out)
    assert result.n_tot == 20


def test_robot_file_on_a_bvh(work):
    robot = shared("robots", "apollo", "apptronik_apollo.xml")
    bvh = shared("motions", "18_15.bvh")
    out = os.path.join(work, "cli")
    run([program("retarget_motion"), "--robot", robot, "--motion", bvh, "--out", out])
    design = lego.robot_design(robot)
    assert design.in_metres and design.name == "apollo"
    result = lego.retarget(robot, bvh)
    compare(result, design, out)
    again = lego.retarget(lego.load_robot(robot), lego.load_human_motion(bvh))
    np.testing.assert_array_equal(again.joints, result.joints)


def test_scaled_row_resampled(work):
    bvh = shared("motions", "79_02.bvh")
    out = os.path.join(work, "cli")
    run([program("retarget_motion"), "--dataset-row", "g1", "--scale", 0.3, "--fps", 10, "--motion", bvh, "--out", out])
    design = lego.dataset_design("g1").rescaled(0.3)
    result = lego.retarget(lego.dataset_design("g1"), bvh, fps=10, scale=0.3)
    compare(result, design, out)
    assert result.metres_per_unit == 1 and abs(1 / lego.load_motion(bvh, fps=10).frame_time - 10) < 1e-9


def test_retarget_errors(work):
    with pytest.raises(lego.ParseError, match="cannot open"):
        lego.retarget(lego.humanoid(), os.path.join(work, "none.bvh"))
    with pytest.raises(TypeError, match="expected a lego.Design"):
        lego.retarget(42, "wave")
    with pytest.raises(ValueError, match="fps applies to a motion read from a file"):
        lego.retarget(lego.humanoid(), lego.load_motion("wave"), fps=10)
    with pytest.raises(lego.Error, match="no row 'nobody'"):
        lego.dataset_design("nobody")
    with pytest.raises(ValueError, match="scale must be finite and > 0"):
        lego.retarget(lego.dataset_design("apollo"), "wave", scale=-1)
    with pytest.raises(ValueError, match="l_shoulder"):
        lego.retarget(lego.load_robot(source("tests", "data", "wild", "ur5", "ur5_robot.urdf")).model, "wave")
