"""lego.Model / Data / fk / Jacobians / ik / ik_trajectory / load_robot against the C++ programs and
an independent numpy product of exponentials; numpy layouts; the exceptions."""
import glob
import os
import subprocess

import numpy as np
import pytest

import lego
from conftest import program, source

WILD = sorted(glob.glob(source("tests", "data", "wild", "*", "*.xml")) + glob.glob(source("tests", "data", "wild", "*", "*.urdf")))


def rotation(axis, angle):
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + np.sin(angle) * k + (1 - np.cos(angle)) * k @ k


def numpy_fk(model, q):
    """World frame origins (frames x 3) at q by the space-frame product of exponentials, joint by
    joint along each frame's path, from the model's reference axes and anchors only."""
    axes, anchors, parents = model.joint_axes(), model.joint_anchors(), model.joint_parents
    theta = q - model.reference_configuration()
    motions = []
    for j in range(model.num_joints):
        R = rotation(axes[:, j], theta[j])
        p = anchors[:, j] - R @ anchors[:, j]  # rotation about the line through the anchor
        if parents[j] >= 0:
            Rp, pp = motions[parents[j]]
            R, p = Rp @ R, Rp @ p + pp
        motions.append((R, p))
    out = model.frame_positions().T.copy()
    for f, j in enumerate(model.frame_joints):
        if j >= 0:
            R, p = motions[j]
            out[f] = R @ out[f] + p
    return out


@pytest.fixture
def humanoid():
    return lego.humanoid()


def random_q(model, rng):
    return rng.uniform(model.lower_limits, model.upper_limits)


def test_humanoid_model(humanoid):
    assert humanoid.num_joints == 20 and humanoid.num_frames == 6
    assert humanoid.frame_names == lego.joi_names
    assert humanoid.joint_names[0] == "torso_yaw" and humanoid.joint_index("l_elbow") == humanoid.joint_names.index("l_elbow")
    assert humanoid.joint_axes().shape == (3, 20) and humanoid.joint_anchors().shape == (3, 20)
    assert humanoid.joint_types == ["revolute"] * 20 and humanoid.limited.dtype == bool and humanoid.limited.all()
    np.testing.assert_array_equal(humanoid.upper_limits[humanoid.joint_index("l_elbow")], 0.0)


def test_fk_matches_numpy_product_of_exponentials(humanoid):
    data = lego.Data(humanoid)
    rng = np.random.default_rng(1)
    for _ in range(20):
        q = random_q(humanoid, rng)
        lego.fk(humanoid, data, q)
        np.testing.assert_allclose(data.frame_positions, numpy_fk(humanoid, q), rtol=0, atol=1e-14)
    lego.fk(humanoid, data, humanoid.reference_configuration())  # at the reference: the model's own numbers
    np.testing.assert_array_equal(data.joint_axes, humanoid.joint_axes())
    np.testing.assert_array_equal(data.joint_anchors, humanoid.joint_anchors())
    np.testing.assert_array_equal(data.frame_positions, humanoid.frame_positions().T)
    np.testing.assert_array_equal(data.frame_rotations, np.broadcast_to(np.eye(3), (6, 3, 3)))


def test_data_arrays_are_views(humanoid):
    data = lego.Data(humanoid)
    lego.fk(humanoid, data, np.zeros(20))
    axes, positions = data.joint_axes, data.frame_positions
    assert not axes.flags.writeable and not positions.flags.writeable
    assert axes.flags.f_contiguous and positions.base is not None
    before = positions.copy()
    q = np.full(20, 0.3)
    lego.fk(humanoid, data, q)
    assert not np.array_equal(positions, before)  # the same memory, updated by fk
    del data  # the views keep their Data alive
    np.testing.assert_allclose(positions, numpy_fk(humanoid, q), atol=1e-14)


def test_configuration_layouts_and_dtypes(humanoid):
    data = lego.Data(humanoid)
    q = np.random.default_rng(2).uniform(-0.5, 0.5, 40)
    lego.fk(humanoid, data, q[::2].copy())
    reference = data.frame_positions.copy()
    lego.fk(humanoid, data, q[::2])  # strided: converted
    np.testing.assert_array_equal(data.frame_positions, reference)
    lego.fk(humanoid, data, list(q[::2]))
    np.testing.assert_array_equal(data.frame_positions, reference)
    q32 = q[::2].astype(np.float32)  # float32 is converted to float64 (docs/python.md)
    lego.fk(humanoid, data, q32)
    converted = data.frame_positions.copy()
    lego.fk(humanoid, data, q32.astype(np.float64))
    np.testing.assert_array_equal(data.frame_positions, converted)
    lego.fk(humanoid, data, np.zeros(20, dtype=np.int64))
    np.testing.assert_array_equal(data.frame_positions, humanoid.frame_positions().T)


def test_jacobians_match_finite_differences(humanoid):
    data = lego.Data(humanoid)
    q = random_q(humanoid, np.random.default_rng(3))
    lego.fk(humanoid, data, q)
    J = lego.frame_point_jacobian(humanoid, data, "r_wrist")
    np.testing.assert_array_equal(J, lego.frame_point_jacobian(humanoid, data, 5))
    h = 1e-6
    numeric = np.empty((3, 20))
    for j in range(20):
        dq = np.zeros(20)
        dq[j] = h
        numeric[:, j] = (numpy_fk(humanoid, q + dq)[5] - numpy_fk(humanoid, q - dq)[5]) / (2 * h)
    np.testing.assert_allclose(J, numeric, atol=1e-8)
    p = data.frame_positions[5]
    np.testing.assert_array_equal(lego.point_jacobian(humanoid, data, humanoid.frame_joints[5], p), J)
    S = lego.space_jacobian(humanoid, data)
    np.testing.assert_array_equal(S[:3], data.joint_axes)
    np.testing.assert_allclose(S[3:], -np.cross(data.joint_axes.T, data.joint_anchors.T).T, atol=1e-15)
    Sf = lego.frame_space_jacobian(humanoid, data, "l_shoulder")
    assert Sf.shape == (6, 20) and not Sf[:, humanoid.joint_index("r_elbow")].any()


def test_ik_reaches_reachable_targets_within_limits(humanoid):
    data = lego.Data(humanoid)
    rng = np.random.default_rng(4)
    goal = np.clip(rng.uniform(-0.6, 0.6, 20), humanoid.lower_limits + 0.1, humanoid.upper_limits - 0.1)
    lego.fk(humanoid, data, goal)
    targets = [lego.IkTarget(f, data.frame_positions[f].copy()) for f in range(6)]
    options = lego.IkOptions()
    options.max_iterations = 500
    start = np.clip(goal + rng.uniform(-0.2, 0.2, 20), humanoid.lower_limits, humanoid.upper_limits)
    q, result = lego.ik(humanoid, data, targets, start, options)
    assert result.status == lego.IkStatus.converged and result.max_error <= options.tolerance
    assert np.all(q >= humanoid.lower_limits) and np.all(q <= humanoid.upper_limits)
    np.testing.assert_allclose(data.frame_positions, [t.position for t in targets], atol=1e-6)
    # Tuples and frame names are targets too.
    q2, r2 = lego.ik(humanoid, data, [(t.frame, t.position) for t in targets], start, options)
    q3, _ = lego.ik(humanoid, data, [(lego.joi_names[t.frame], t.position, 1.0) for t in targets], start, options)
    np.testing.assert_array_equal(q, q2)
    np.testing.assert_array_equal(q, q3)


def test_ik_trajectory_is_warm_started_ik(humanoid):
    data = lego.Data(humanoid)
    rng = np.random.default_rng(5)
    frames = ["l_wrist", "r_wrist", "l_elbow"]
    steps = []
    q = random_q(humanoid, rng)
    for _ in range(12):
        q = np.clip(q + rng.normal(0, 0.05, 20), humanoid.lower_limits, humanoid.upper_limits)
        lego.fk(humanoid, data, q)
        steps.append([data.frame_positions[humanoid.frame_index(f)] for f in frames])
    positions = np.array(steps)
    Q, status, iterations, error = lego.ik_trajectory(humanoid, frames, positions)
    assert Q.shape == (12, 20) and len(status) == 12 and iterations.shape == (12,)
    warm = humanoid.reference_configuration()
    for s in range(12):
        warm, r = lego.ik(humanoid, data, [(f, positions[s, k]) for k, f in enumerate(frames)], warm)
        np.testing.assert_array_equal(Q[s], warm)
        assert status[s] == r.status and iterations[s] == r.iterations and error[s] == r.max_error
    # A Fortran-order copy and float32 positions are converted; the result is the same bits.
    Qf, *_ = lego.ik_trajectory(humanoid, frames, np.asfortranarray(positions))
    np.testing.assert_array_equal(Qf, Q)
    Q32, *_ = lego.ik_trajectory(humanoid, frames, positions.astype(np.float32))
    Q64, *_ = lego.ik_trajectory(humanoid, frames, positions.astype(np.float32).astype(np.float64))
    np.testing.assert_array_equal(Q32, Q64)


def test_errors_are_python_exceptions(humanoid):
    data = lego.Data(humanoid)
    with pytest.raises(ValueError, match="configuration has 3 entries, but the model has 20 joints"):
        lego.fk(humanoid, data, np.zeros(3))
    with pytest.raises(ValueError, match="not finite"):
        lego.fk(humanoid, data, np.full(20, np.nan))
    with pytest.raises(TypeError):
        lego.fk(humanoid, data, "twenty")
    with pytest.raises(TypeError):
        lego.fk(humanoid, data, np.zeros((4, 5)))
    other = lego.load_robot(WILD[0])
    with pytest.raises(ValueError, match="data was made for a model"):
        lego.fk(other.model, data, np.zeros(other.model.num_joints))
    lego.fk(humanoid, data, np.zeros(20))
    with pytest.raises(ValueError, match="frame index 6 is out of range"):
        lego.frame_point_jacobian(humanoid, data, 6)
    with pytest.raises(ValueError, match="joint index"):
        lego.point_jacobian(humanoid, data, 20, np.zeros(3))
    with pytest.raises(KeyError, match="no frame named 'head'"):
        lego.frame_point_jacobian(humanoid, data, "head")
    with pytest.raises(KeyError):
        humanoid.joint_index("nope")
    with pytest.raises(ValueError, match="target 0 has weight -1"):
        lego.ik(humanoid, data, [(0, np.zeros(3), -1.0)], np.zeros(20))
    with pytest.raises(ValueError, match=r"positions must be \(steps, 2, 3\)"):
        lego.ik_trajectory(humanoid, ["l_wrist", "r_wrist"], np.zeros((4, 3, 3)))
    with pytest.raises(ValueError, match="expected a 3-D array"):
        lego.ik_trajectory(humanoid, ["l_wrist"], np.zeros((4, 3)))
    with pytest.raises(ValueError, match="joint_motion: joint index 99"):
        data.joint_motion(99)


def test_robot_files_match_inspect_model():
    inspect = program("inspect_model")
    assert len(WILD) >= 10
    loaded = 0
    for path in WILD:
        p = subprocess.run([inspect, "--csv", path], capture_output=True, text=True)
        if p.returncode != 0:  # a file inspect_model refuses (an MJCF include): the same error
            with pytest.raises(lego.ParseError) as e:
                lego.load_robot(path)
            assert p.stderr.strip() == "inspect_model: " + str(e.value)
            continue
        loaded += 1
        robot = lego.load_robot(path)
        rows = p.stdout.splitlines()
        assert rows[0] == "joint,type,body,axis_x,axis_y,axis_z,anchor_x,anchor_y,anchor_z,limited,lower,upper"
        ours = [
            f"{j.name},{j.type},{robot.body_names[j.body]}," + ",".join("%.12g" % v for v in (*j.axis, *j.anchor)) +
            f",{int(j.limited)},{j.lower:.12g},{j.upper:.12g}" for j in robot.declared_joints()
        ]
        assert ours == rows[1:], path
        # The Model's joints (a ball expands into three hinges) carry the same axes and anchors.
        model = robot.model
        for j in robot.declared_joints():
            if j.model_joint >= 0:
                np.testing.assert_array_equal(model.joint_axes()[:, j.model_joint], j.axis)
                np.testing.assert_array_equal(model.joint_anchors()[:, j.model_joint], j.anchor)
    assert loaded >= 10


def test_parse_errors_carry_the_location(work):
    bad = source("tests", "data", "bad", "mjcf_nan_pos.xml")
    with pytest.raises(lego.ParseError) as e:
        lego.load_robot(bad)
    assert e.value.file == bad and e.value.line == 3 and e.value.column > 0
    assert "finite" in e.value.message and str(e.value).startswith(f"{bad}:3:")
    assert isinstance(e.value, lego.Error) and isinstance(e.value, RuntimeError)
    missing = os.path.join(work, "missing.urdf")
    with pytest.raises(lego.ParseError, match="cannot open") as e:
        lego.load_robot(missing)
    assert e.value.file == missing
    text = os.path.join(work, "robot.txt")
    with open(text, "w") as f:
        f.write("<robot name='r'>\n  <link name='a'/>\n  <joint name='j' type='revolute'>\n</robot>\n")
    with pytest.raises(lego.ParseError) as e:
        lego.load_robot(text)
    assert e.value.file == text and e.value.line >= 3
