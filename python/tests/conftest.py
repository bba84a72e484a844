"""Shared fixtures of the Python tests (python/CMakeLists.txt runs each file as a ctest python_<name>).

The references are the command-line programs of the same build, whose paths ctest passes in the
environment (LEGO_INSPECT_MODEL, LEGO_RETARGET_MOTION, LEGO_DESIGN_ROBOT, ...); the shared robot
and motion files come from LEGO_SHARED_DATA_DIR. A test that lacks one of them skips; a file whose
every test skipped exits 77, which ctest reports as skipped.
"""
import os
import shutil
import subprocess

import pytest

SOURCE_DIR = os.environ.get("LEGO_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
SHARED_DIR = os.environ.get("LEGO_SHARED_DATA_DIR", os.path.join(SOURCE_DIR, "..", "shared", "data"))


def program(name):
    """The path of a command-line program of this build, or skip."""
    path = os.environ.get("LEGO_" + name.upper(), "")
    if not path or not os.path.exists(path):
        pytest.skip(f"{name} is not built (LEGO_{name.upper()})")
    return path


def run(args, **kwargs):
    """Runs a program; fails with its stderr when it exits non-zero; returns its stdout."""
    p = subprocess.run([str(a) for a in args], capture_output=True, text=True, **kwargs)
    if p.returncode != 0:
        raise AssertionError(f"{args[0]} exited {p.returncode}:\n{p.stderr}")
    return p.stdout


def shared(*parts):
    """A file of the shared data folder, or skip."""
    path = os.path.join(SHARED_DIR, *parts)
    if not SHARED_DIR or not os.path.exists(path):
        pytest.skip(f"no shared data ({path})")
    return path


def source(*parts):
    return os.path.join(SOURCE_DIR, *parts)


@pytest.fixture
def work(request):
    """A fresh directory for one test's files (under LEGO_TEST_WORK_DIR when ctest runs it)."""
    root = os.environ.get("LEGO_TEST_WORK_DIR")
    if not root:
        return str(request.getfixturevalue("tmp_path"))
    path = os.path.join(root, request.node.name)
    shutil.rmtree(path, ignore_errors=True)
    os.makedirs(path)
    return path


def pytest_sessionfinish(session, exitstatus):
    reporter = session.config.pluginmanager.get_plugin("terminalreporter")
    if reporter is None or exitstatus != 0:
        return
    passed = len(reporter.stats.get("passed", []))
    skipped = len(reporter.stats.get("skipped", []))
    if passed == 0 and skipped > 0:
        session.exitstatus = 77
