"""python/examples/retarget_and_plot.py runs: it prints the scores lego.retarget gives, and plots
when matplotlib is there (the plot test skips without it)."""
import importlib.util
import os
import subprocess
import sys

import pytest

import lego
from conftest import shared

EXAMPLE = os.path.join(os.path.dirname(__file__), "..", "examples", "retarget_and_plot.py")


def example(*args, cwd):
    p = subprocess.run([sys.executable, EXAMPLE, *args], capture_output=True, text=True, cwd=cwd)
    assert p.returncode == 0, p.stderr
    return p.stdout


def test_scores_are_printed(work):
    out = example("dance", cwd=work)
    r = lego.retarget(lego.humanoid(), "dance")
    assert f"PA-MPJPE {r.pa_mpjpe_mm:.2f} mm, N_tot 20" in out
    if importlib.util.find_spec("matplotlib") is None:
        assert "matplotlib is not installed: skipping the plot" in out


def test_a_robot_file(work):
    robot = shared("robots", "apollo", "apptronik_apollo.xml")
    out = example("wave", "--robot", robot, cwd=work)
    assert f"PA-MPJPE {lego.retarget(robot, 'wave').pa_mpjpe_mm:.2f} mm" in out


def test_plot(work):
    if importlib.util.find_spec("matplotlib") is None:
        pytest.skip("no matplotlib")
    out = example("swim", "--out", "swim.png", cwd=work)
    assert "wrote swim.png" in out and os.path.getsize(os.path.join(work, "swim.png")) > 1000
