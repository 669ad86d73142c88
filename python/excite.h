// underact.excite: an exciting run for identification (runtime/ident/excite_request.h,
// docs/identification.md "Exciting runs"), as `underact excite` optimises it: its scenario's
// text, written to `out` where given, and the optimiser's result in a dict of NumPy arrays.
#pragma once

#include <pybind11/pybind11.h>

namespace underact::python {

namespace py = pybind11;

/// Adds excite(robot, out=None, duration=10, harmonics=4, base_frequency=0.2, seed=1,
/// restarts=4, iterations=200, max_speed=2, max_passive_speed=12, max_torque=5, range_deg=90,
/// initial_deg=[], kp=400, kd=40) to the module.
void bind_excite(py::module_& m);

}  // namespace underact::python
