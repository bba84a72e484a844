"""BVH motions, the human JOI and the embedded motions against inspect_motion and the files they come
from; HumanMotion layouts; the exceptions."""
import numpy as np
import pytest

import lego
from conftest import program, run, shared, source


def embedded_table(motion_id):
    """The rows of data/motions/<id>_joi.csv: neck (3), then the 6 JOI (18) per frame."""
    with open(source("data", "motions", motion_id + "_joi.csv")) as f:
        rows = [line for line in f if not line.startswith("#")][1:]  # the comments, then the header
    return np.array([[float(v) for v in row.split(",")[1:]] for row in rows])


def test_embedded_motions_are_the_files():
    assert lego.embedded_motions == ["wave", "dance", "swim"]
    for name, motion_id in zip(lego.embedded_motions, ["141_16", "18_15", "79_02"]):
        m = lego.load_motion(name)
        table = embedded_table(motion_id)
        assert m.num_frames == len(table) and m.joi.shape == (len(table), 6, 3) and m.neck.shape == (len(table), 3)
        np.testing.assert_array_equal(m.neck, table[:, :3])
        np.testing.assert_array_equal(m.joi.reshape(len(table), 18), table[:, 3:])
        assert m.fps == pytest.approx(15, rel=1e-5)  # frame_time 0.0666668 s
        u = lego.load_user_motion(name)
        assert (u.name, u.skeleton, u.units) == (name, "embedded", "embedded")
        np.testing.assert_array_equal(u.motion.joi, m.joi)


def test_views_share_the_motion_memory():
    m = lego.load_motion("wave")
    joi = m.joi
    assert joi.flags.c_contiguous and not joi.flags.writeable
    assert np.shares_memory(joi, m.joi)
    del m
    assert np.isfinite(joi).all()  # the view keeps the motion alive


def test_motion_from_arrays_in_any_layout():
    m = lego.load_motion("dance")
    a = lego.HumanMotion(m.joi, m.neck, m.frame_time)
    np.testing.assert_array_equal(a.joi, m.joi)
    f = lego.HumanMotion(np.asfortranarray(m.joi), np.asfortranarray(m.neck), m.frame_time)
    np.testing.assert_array_equal(f.joi, m.joi)
    np.testing.assert_array_equal(f.neck, m.neck)
    s = lego.HumanMotion(m.joi.astype(np.float32), m.neck.astype(np.float32), m.frame_time)
    np.testing.assert_array_equal(s.joi, m.joi.astype(np.float32).astype(np.float64))
    assert lego.retarget(lego.humanoid(), a).pa_mpjpe_mm == lego.retarget(lego.humanoid(), "dance").pa_mpjpe_mm
    with pytest.raises(ValueError, match="frames x 6 x 3"):
        lego.HumanMotion(np.zeros((4, 5, 3)), np.zeros((4, 3)), 0.1)
    with pytest.raises(ValueError, match="expected a 2-D array"):
        lego.HumanMotion(np.zeros((4, 6, 3)), np.zeros(12), 0.1)
    with pytest.raises(ValueError, match="frame_time"):
        lego.HumanMotion(np.zeros((4, 6, 3)), np.zeros((4, 3)), 0.0)
    with pytest.raises(ValueError, match="finite"):
        lego.HumanMotion(np.full((4, 6, 3), np.nan), np.zeros((4, 3)), 0.1)


def test_bvh_positions_match_inspect_motion():
    inspect = program("inspect_motion")
    path = shared("motions", "18_15.bvh")
    bvh = lego.load_bvh(path)
    assert bvh.num_joints == len(bvh.joint_names) and bvh.values.shape[0] == bvh.num_frames
    for frame in (0, 7, bvh.num_frames - 1):
        rows = run([inspect, path, "--csv", "--frame", frame, "--scale", 0.056444]).splitlines()[1:]
        ours = bvh.positions(frame, scale=0.056444)
        assert len(rows) == bvh.num_joints
        for j, row in enumerate(rows):
            k, name, *xyz = row.split(",")
            assert (int(k), name) == (frame, bvh.joint_names[j])
            np.testing.assert_array_equal(ours[j], [float(v) for v in xyz])  # shortest round-trip text: exact
    every = bvh.positions()
    assert every.shape == (bvh.num_frames, bvh.num_joints, 3)
    np.testing.assert_array_equal(every[7], bvh.positions(7))
    with pytest.raises(IndexError):
        bvh.positions(bvh.num_frames)


def test_human_motion_of_a_bvh_is_the_embedded_one():
    """The embedded motions were prepared from the shared BVH files (reproduce_paper --export-motions)."""
    m = lego.load_human_motion(shared("motions", "141_16.bvh"))
    e = lego.load_motion("wave")
    assert m.tpose_dropped and m.num_frames == e.num_frames
    np.testing.assert_array_equal(m.joi, e.joi)
    np.testing.assert_array_equal(m.facing, e.facing)
    u = lego.load_user_motion(shared("motions", "141_16.bvh"))
    assert u.skeleton == "motionbuilder" and u.units == "cmu" and not u.resampled
    np.testing.assert_array_equal(u.motion.joi, e.joi)
    slow = lego.load_user_motion(shared("motions", "141_16.bvh"), fps=10)
    assert slow.resampled and slow.motion.fps == pytest.approx(10)


def test_motion_errors(work):
    with pytest.raises(lego.ParseError, match="cannot open"):
        lego.load_motion(work + "/missing.bvh")
    bad = source("tests", "data", "bad", "bvh_wrong_channel_count.bvh")
    with pytest.raises(lego.ParseError) as e:
        lego.load_bvh(bad)
    assert e.value.file == bad and e.value.line > 0
    with pytest.raises(ValueError, match="fps must be positive"):
        lego.load_user_motion("wave", fps=0)
