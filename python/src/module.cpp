// The lego Python module (lego._lego; the package lego re-exports it, docs/python.md): the errors as
// Python exceptions, the shared helpers, and every area's registration.
#include <Python.h>

#include "common.hpp"

#ifndef LEGO_SOURCE_DATA_DIR
#define LEGO_SOURCE_DATA_DIR ""
#endif
#ifndef LEGO_VERSION
#define LEGO_VERSION "unknown"
#endif

namespace lego_python {

void require_dims(const CArray& a, int dims, const char* what) {
  if (a.ndim() != dims)
    throw lego::InvalidArgument(std::string(what) + ": expected a " + std::to_string(dims) + "-D array, got " + std::to_string(a.ndim()) +
                                "-D");
}

namespace {
std::string module_data_dir;
}

std::string data_dir_or_default(const py::object& given) {
  if (!given.is_none()) return given.cast<std::string>();
  if (module_data_dir.empty()) throw lego::Error("no data folder: call lego.set_data_dir(path to lego's data/)");
  return module_data_dir;
}

std::function<void(double, const std::string&)> progress_callback(py::object callback) {
  // Borrowed: the caller's argument keeps the callable alive for the call, and copies of the
  // std::function (made without the GIL) must not touch reference counts.
  PyObject* cb = callback.is_none() ? nullptr : callback.ptr();
  return [cb](double fraction, const std::string& message) {
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    if (cb) {
      const py::handle function(cb);
      function(fraction, message);
    }
  };
}

}  // namespace lego_python

PYBIND11_MODULE(_lego, m) {
  namespace py = pybind11;
  m.doc() = "lego: data-driven robot kinematic design (the C++ toolkit's Python bindings; docs/python.md)";
  m.attr("__version__") = LEGO_VERSION;
  m.attr("_source_data_dir") = LEGO_SOURCE_DATA_DIR;

  // lego::Error → lego.Error (a RuntimeError), lego::ParseError → lego.ParseError (a lego.Error, with
  // file, line, column and message), lego::InvalidArgument → ValueError.
  static py::exception<lego::Error> error(m, "Error", PyExc_RuntimeError);
  static py::exception<lego::ParseError> parse_error(m, "ParseError", error.ptr());
  error.doc() = "An error lego raised: a file it cannot use, a design that cannot be scored.";
  parse_error.doc() =
      "A file (or text) lego could not read as what it claims to be. Attributes: file, line and column (1-based, 0 = unknown) "
      "and message (without the location).";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const lego::ParseError& e) {
      py::object instance = py::handle(parse_error.ptr())(e.what());
      instance.attr("file") = e.file();
      instance.attr("line") = e.line();
      instance.attr("column") = e.column();
      instance.attr("message") = e.message();
      PyErr_SetObject(parse_error.ptr(), instance.ptr());
    } catch (const lego::InvalidArgument& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const lego::Error& e) {
      PyErr_SetString(error.ptr(), e.what());
    }
  });

  m.def("set_data_dir", [](const std::string& path) { lego_python::module_data_dir = path; }, py::arg("path"),
        "Where lego's data/ folder is (robots_screw.csv, robots_dh.csv, joint_ranges.csv, motions/, curation/): the default "
        "of every data_dir argument.");
  m.def("data_dir", [] { return lego_python::module_data_dir; }, "The data/ folder every data_dir argument defaults to.");

  lego_python::register_kinematics(m);
  lego_python::register_motion(m);
  lego_python::register_latent(m);
  lego_python::register_design(m);
}
