"""lego: data-driven robot kinematic design, from Python.

The bindings of the C++ toolkit lego, which implements "LEGO: Latent-space Exploration for
Geometry-aware Optimization of Humanoid Kinematic Design" (ICRA 2026). docs/python.md has the
whole API; in short::

    import lego
    robot = lego.load_robot("my_robot/robot.xml")      # MJCF or URDF
    run = lego.retarget(robot, "dance")                 # or a BVH path, as retarget_motion does
    print(run.pa_mpjpe_mm, run.n_tot, run.joints.shape)
    best = lego.design_robot(["my_capture.bvh"], out="robot/")   # design_robot, same files

Arrays are numpy float64. Inputs of another dtype or order are converted (one copy); results of a
computation are new arrays that own their memory; the state of a Data, a HumanMotion or a
RetargetRun is read through read-only views of its memory (no copy). Errors: lego.ParseError (a
file, with file / line / column), ValueError (a bad argument), lego.Error (anything else lego
refuses), KeyError for an unknown joint or frame name.
"""
import os as _os

from . import _lego
from ._lego import *  # noqa: F401,F403  (the bindings; their names are listed in __all__)
from ._lego import Error, ParseError, __version__  # noqa: F401


def _default_data_dir():
    # Installed: the package's own copy of lego's data/; in a build tree: the source tree's.
    here = _os.path.join(_os.path.dirname(_os.path.abspath(__file__)), "data")
    return here if _os.path.isdir(here) else _lego._source_data_dir


set_data_dir(_default_data_dir())  # noqa: F405

__all__ = sorted(name for name in dir(_lego) if not name.startswith("_")) + ["__version__"]
