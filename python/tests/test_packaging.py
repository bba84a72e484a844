"""`cmake --install` of the python component into a scratch prefix, then `import lego` from there in
a clean environment (PYTHONPATH the installed dist-packages only, run outside the build tree): the
module, its package and its data are all installed, and it computes what the build tree's does."""
import os
import subprocess
import sys

import pytest

import lego


def test_install_and_import(work):
    build, relative = os.environ.get("LEGO_BUILD_DIR"), os.environ.get("LEGO_PYTHON_INSTALL_DIR")
    cmake = os.environ.get("CMAKE_COMMAND", "cmake")
    if not build or not relative:
        pytest.skip("not run by ctest (LEGO_BUILD_DIR, LEGO_PYTHON_INSTALL_DIR)")
    prefix = os.path.join(work, "prefix")
    subprocess.run([cmake, "--install", build, "--prefix", prefix, "--component", "python"], check=True, capture_output=True)
    site = os.path.join(prefix, relative)
    for f in ("lego/__init__.py", "lego/data/robots_screw.csv", "lego/data/motions/141_16_joi.csv", "lego/data/curation/apollo.xml"):
        assert os.path.exists(os.path.join(site, f)), f
    assert [f for f in os.listdir(os.path.join(site, "lego")) if f.startswith("_lego") and f.endswith(".so")]
    script = (
        "import lego, sys; "
        "print(lego.__file__); print(lego.data_dir()); "
        "print(repr(lego.retarget(lego.dataset_design('apollo'), 'wave').J.value))"
    )
    env = {"PATH": "/usr/bin:/bin", "PYTHONPATH": site, "PYTHONNOUSERSITE": "1"}
    p = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, env=env, cwd=work)
    assert p.returncode == 0, p.stderr
    file, data, value = p.stdout.splitlines()
    assert file.startswith(site) and data == os.path.join(site, "lego", "data")
    assert float(value) == lego.retarget(lego.dataset_design("apollo"), "wave").J.value


def test_install_dir_is_on_the_interpreters_path():
    """For the prefixes Debian's python3 reads (/usr and /usr/local), the configured destination is on
    its sys.path."""
    relative = os.environ.get("LEGO_PYTHON_INSTALL_DIR")
    if not relative:
        pytest.skip("not run by ctest (LEGO_PYTHON_INSTALL_DIR)")
    import site

    for prefix in ("/usr", "/usr/local"):
        expected = "lib/python3/dist-packages" if prefix == sys.prefix else "lib/python%d.%d/dist-packages" % sys.version_info[:2]
        if os.path.join(prefix, expected) not in site.getsitepackages():
            pytest.skip("not Debian's python3 layout")
    assert os.path.join("/usr/local", relative) in site.getsitepackages() or os.path.join("/usr", relative) in site.getsitepackages()
