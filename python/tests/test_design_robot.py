"""lego.design_robot against the design_robot command on the same inputs: the same best design and J,
and the same seven files byte for byte (a small study, so it runs in seconds)."""
import os

import numpy as np
import pytest

import lego
from conftest import program, run, shared

FILES = ["best.xml", "best.urdf", "viewer.html", "convergence.svg", "pareto.svg", "evaluations.csv", "report.md"]


def read(path):
    with open(path, "rb") as f:
        return f.read()


def check_same_as_command(work, args, **kwargs):
    """Runs the command with args (in its --help order, as result.command writes them) and
    lego.design_robot with kwargs; returns the result."""
    cli = os.path.join(work, "cli")
    last = run([program("design_robot"), *args, "--quiet", "--out", cli]).splitlines()[-1]
    out = os.path.join(work, "python")
    r = lego.design_robot(out=out, **kwargs)
    assert r.command == "design_robot " + " ".join(str(a) for a in args)
    fields = dict(f.split("=") for f in last.split())
    assert fields["J"] == "%.4f" % r.J.value and fields["PA-MPJPE_mm"] == "%.4f" % r.J.pa_mpjpe_sum_mm
    assert int(fields["N_tot"]) == r.n_tot and int(fields["evaluations"]) == len(r.evaluations["J"])
    files = r.files()
    assert sorted(files) == sorted(FILES)
    for name in FILES:
        assert read(os.path.join(cli, name)) == read(os.path.join(out, name)), name
        assert files[name] == read(os.path.join(out, name)), name
    return r


def test_two_weighted_motions(work):
    r = check_same_as_command(work, ["--motion", "wave", "--motion", "swim", "--weight", 2, "--evaluations", 10, "--seeds", 2],
                              motions=["wave", "swim"], weights=[1, 2], seeds=2, evaluations=10)
    e = r.evaluations
    assert e["z"].shape == (20, 2) and list(e["run"]) == [0] * 10 + [1] * 10
    assert r.J.value == np.min(e["J"]) and r.J.value == r.best_so_far.min()
    np.testing.assert_array_equal(r.z, e["z"][np.argmin(e["J"])])
    assert [m.name for m in r.motions] == ["wave", "swim"] and r.metres_per_unit > 0
    assert r.robot.in_metres and r.robot.model.num_joints == r.n_tot == r.model.num_joints
    # The robot in metres: base-to-neck is the performer's.
    shoulders = r.robot.model.frame_positions()[:, [0, 3]].mean(axis=1)
    assert np.linalg.norm(shoulders) == pytest.approx(r.base_to_neck, rel=1e-12)


def test_feasible_designs_with_torques(work):
    check_same_as_command(work, ["--motion", "dance", "--collisions", "on", "--torque", "on", "--evaluations", 6, "--seeds", 1],
                          motions=["dance"], collisions=True, torque=True, seeds=1, evaluations=6)


def test_a_bvh_with_another_search(work):
    bvh = shared("motions", "141_16.bvh")
    check_same_as_command(work, ["--motion", bvh, "--method", "lego_plus", "--evaluations", 8, "--seeds", 2],
                          motions=[bvh], method="lego_plus", seeds=2, evaluations=8)


def test_progress_threads_and_errors(work):
    seen = []
    a = lego.design_robot(["wave"], seeds=2, evaluations=4, threads=1, progress=lambda f, m: seen.append((f, m)))
    b = lego.design_robot(["wave"], seeds=2, evaluations=4, threads=2)
    assert a.files() == b.files()  # no result depends on the thread count
    fractions = [f for f, _ in seen]
    assert fractions == sorted(fractions) and fractions[-1] == 1.0 and any("evaluations" in m for _, m in seen)

    class Stop(Exception):
        pass

    def stop(fraction, message):
        if fraction > 0.5:
            raise Stop(message)

    with pytest.raises(Stop):
        lego.design_robot(["wave"], seeds=2, evaluations=4, progress=stop)
    with pytest.raises(ValueError, match="unknown model 'vae'"):
        lego.design_robot(["wave"], model="vae")
    with pytest.raises(ValueError, match="unknown method"):
        lego.design_robot(["wave"], method="grid")
    with pytest.raises(ValueError, match="one weight per motion"):
        lego.design_robot(["wave", "swim"], weights=[1])
    with pytest.raises(ValueError, match="the baseline has no latent model"):
        lego.design_robot(["wave"], model="baseline", latent=os.path.join(work, "model.txt"))
    with pytest.raises(lego.ParseError, match="cannot open") as e:
        lego.design_robot([os.path.join(work, "missing.bvh")])
    assert e.value.file.endswith("missing.bvh")
