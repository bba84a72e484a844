#pragma once
// What the binding's translation units share: pybind11 with numpy and Eigen, the registration
// functions of each area, and the few helpers that make the numpy conventions of docs/python.md hold
// everywhere (float64 in and out, C or Fortran order accepted, copies only where a layout asks).
#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <functional>
#include <string>
#include <vector>

#include "lego/core/error.hpp"

namespace lego::io {
template <class Scalar> struct RobotTpl;
}  // namespace lego::io
namespace lego::retarget {
template <class Scalar> struct HumanMotionTpl;
}  // namespace lego::retarget
namespace lego::pipeline {
template <class Scalar> struct LatentModelsTpl;
template <class Scalar> struct UserMotionTpl;
struct DesignRobotOptions;
}  // namespace lego::pipeline

namespace lego_python {

namespace py = pybind11;

// A float64 array in C order: numpy converts any other dtype or order (one copy), a float64 C-order
// array is used in place.
using CArray = py::array_t<double, py::array::c_style | py::array::forcecast>;
// What the bindings hand numpy as rows × columns (C order, no copy on the way out).
using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// The module's registration, one function per area (python/src/<area>.cpp).
void register_kinematics(py::module_& m);
void register_motion(py::module_& m);
void register_latent(py::module_& m);
void register_design(py::module_& m);

// The data/ folder (robots_screw.csv, motions/, curation/ …): `given` when not None, else the
// module's (lego.set_data_dir; the package sets it on import). Throws lego::Error when neither is set.
std::string data_dir_or_default(const py::object& given);

// Throws lego::InvalidArgument (Python ValueError) unless `a` has `dims` dimensions; `what` names it.
void require_dims(const CArray& a, int dims, const char* what);

// A progress callback from Python, safe to call from the C++ side with the GIL released: it takes
// the GIL, calls `callback(fraction, message)` when given, and turns a pending KeyboardInterrupt
// (or an exception the callback raised) into a C++ exception, so a long call stops at its next step.
std::function<void(double, const std::string&)> progress_callback(py::object callback);

// What several areas need, compiled once in the unit of its area (each instantiates a reader or the
// training): io::load_robot (kinematics.cpp); pipeline::load_retarget_motion and
// load_design_motions (motion.cpp); design_latent_models (latent.cpp).
lego::io::RobotTpl<double> robot_file(const std::string& path);
lego::retarget::HumanMotionTpl<double> retarget_motion_for(const std::string& spec, double fps, const std::string& data_dir);
std::vector<lego::pipeline::UserMotionTpl<double>> design_motions_for(const lego::pipeline::DesignRobotOptions& options);
lego::pipeline::LatentModelsTpl<double> latent_models_for(const lego::pipeline::DesignRobotOptions& options);

}  // namespace lego_python
