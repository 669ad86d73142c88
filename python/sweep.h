// underact.sweep: a sweep file (docs/sweep.md) run on TBB's threads (runtime/sweep/runner.h),
// its cases as the columns of cases.csv and its summary as summary.json's dict. Nothing is
// written: no journal, no output folder, no figures (the command line's `underact sweep` does
// those).
#pragma once

#include <pybind11/pybind11.h>

namespace underact::python {

namespace py = pybind11;

/// Adds _sweep(path, threads) to the module.
void bind_sweep(py::module_& m);

}  // namespace underact::python
