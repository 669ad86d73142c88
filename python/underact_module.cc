// The extension module underact._underact (pybind11): robots (robot.h), simulation runs
// (simulate.h) and identification from logs (identify.h) on NumPy arrays, and the translation of
// underact's errors into Python's. The package python/underact/__init__.py re-exports it;
// docs/python.md is the reference.
#include <pybind11/pybind11.h>

#include "description/yaml_node.h"
#include "python/identify.h"
#include "python/robot.h"
#include "python/simulate.h"
#include "python/sweep.h"
#include "runtime/model/kernel_cache.h"

namespace py = pybind11;

PYBIND11_MODULE(_underact, m) {
  using namespace underact;
  m.doc() = "underact's dynamics, torque laws and simulation on NumPy arrays";

  // underact.SpecError(ValueError): an error in an input file, `FILE:LINE:COL: error: MESSAGE`,
  // with its parts as attributes. Created once and kept for the life of the process.
  static PyObject* spec_error = PyErr_NewExceptionWithDoc(
      "underact.SpecError",
      "An error in an input file (spec, scenario, or a scenario dict): str() is the whole "
      "'FILE:LINE:COL: error: MESSAGE' line; file, line, column (1-based; 0 when the file "
      "could not be read) and message are its parts.",
      PyExc_ValueError, nullptr);
  if (!spec_error) throw py::error_already_set();
  m.attr("SpecError") = py::handle(spec_error);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const description::SpecError& e) {
      py::object err =
          py::reinterpret_steal<py::object>(PyObject_CallFunction(spec_error, "s", e.what()));
      if (!err) return;  // the call set its own Python error
      err.attr("file") = e.file();
      err.attr("line") = e.line();
      err.attr("column") = e.column();
      err.attr("message") = e.message();
      PyErr_SetObject(spec_error, err.ptr());
    } catch (const model::KernelError& e) {
      // A kernel object that is not for the spec is bad input; a tool that failed is not.
      PyErr_SetString(e.bad_input() ? PyExc_ValueError : PyExc_RuntimeError, e.what());
    }
  });

  // As the command line does: kernels for an arm that is not compiled in are generated,
  // compiled and cached on first use (runtime/model/kernel_cache.h, docs/generator.md).
  model::set_kernel_options({true, "", ""});

  python::bind_robot(m);
  python::bind_simulate(m);
  python::bind_sweep(m);
  python::bind_identify(m);
}
