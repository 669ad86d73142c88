// underact.simulate: one scenario run (runtime/sim/simulation.h) from a scenario file or a dict
// in the scenario schema (docs/scenario.md), its trajectory as NumPy arrays and its summary as
// summary.json's dict.
#pragma once

#include <pybind11/pybind11.h>

#include <string>

#include "runtime/io/json.h"

namespace underact::python {

namespace py = pybind11;

/// A Python value in the scenario schema as YAML text: dicts as maps (string keys), lists,
/// tuples and NumPy arrays as sequences, str double-quoted (so that, as in a file, a quoted
/// "1.0" is not a number), bool, None, int and float (shortest round trip) as plain scalars,
/// os.PathLike as its path. py::type_error naming the key path for anything else.
std::string to_yaml(const py::handle& value);

/// A JSON value as Python's json.loads reads its text (the same dict as summary.json's).
py::object to_python(const io::Json& j);

/// Adds _simulate(scenario, backend) and to_yaml() to the module.
void bind_simulate(py::module_& m);

}  // namespace underact::python
