#include "python/excite.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <string>
#include <vector>

#include "description/robot_description.h"
#include "python/robot.h"
#include "runtime/ident/excite_request.h"
#include "runtime/io/write_file.h"

namespace underact::python {

void bind_excite(py::module_& m) {
  m.def(
      "excite",
      [](const py::object& robot, const py::object& out, double duration, int harmonics,
         double base_frequency, double seed, int restarts, int iterations, double max_speed,
         double max_passive_speed, double max_torque, double range_deg,
         const std::vector<double>& initial_deg, double kp, double kd,
         const std::vector<double>& gravity) {
        const description::RobotSpec spec = description::load_robot_description(fs_path(robot));
        ident::ExciteRequest r;
        r.duration = duration;
        r.harmonics = harmonics;
        r.base_hz = base_frequency;
        r.seed = seed;
        r.restarts = restarts;
        r.iterations = iterations;
        r.max_speed = max_speed;
        r.max_passive_speed = max_passive_speed;
        r.max_torque = max_torque;
        r.range_deg = range_deg;
        r.initial_deg = initial_deg;
        r.kp = kp;
        r.kd = kd;
        r.gravity = gravity;
        const std::string path = out.is_none() ? std::string() : fs_path(out);
        ident::ExciteResult res;
        try {
          py::gil_scoped_release release;
          res = ident::excite(spec, r, ident::OptionStyle::keyword, path);
        } catch (const ident::ExciteRequestError& e) {
          throw py::value_error(e.what());
        }
        if (!path.empty()) {
          try {
            io::write_atomically(path, [&](std::ostream& f) { f << res.scenario; });
          } catch (const std::runtime_error& e) {
            throw py::value_error(std::string("out: ") + e.what());
          }
        }
        const ident::Excitation& e = res.excitation;
        py::dict d;
        d["scenario"] = res.scenario;
        d["condition"] = e.condition;
        d["evaluations"] = e.evaluations;
        d["seconds"] = res.seconds;
        d["backend"] = res.backend;
        d["a"] = to_matrix(e.a);
        d["b"] = to_matrix(e.b);
        d["offset"] = to_array(e.offset);
        d["q0"] = to_array(e.q0);
        d["qd0"] = to_array(e.qd0);
        d["min_q"] = to_array(e.min_q);
        d["max_q"] = to_array(e.max_q);
        d["peak_speed"] = to_array(e.peak_speed);
        d["peak_torque"] = to_array(e.peak_torque);
        d["torque_limit"] = to_array(res.options.torque);
        return d;
      },
      py::arg("robot"), py::arg("out") = py::none(), py::arg("duration") = 10.0,
      py::arg("harmonics") = 4, py::arg("base_frequency") = 0.2, py::arg("seed") = 1.0,
      py::arg("restarts") = 4, py::arg("iterations") = 200, py::arg("max_speed") = 2.0,
      py::arg("max_passive_speed") = 12.0, py::arg("max_torque") = 5.0, py::arg("range_deg") = 90.0,
      py::arg("initial_deg") = std::vector<double>{}, py::arg("kp") = 400.0, py::arg("kd") = 40.0,
      py::arg("gravity") = std::vector<double>{},
      "The exciting run of the arm `robot` (a spec path) for identification, as `underact "
      "excite` optimises it (docs/identification.md): a dict with scenario (the YAML text of "
      "the scenario underact simulate and underact uarm run), condition (of the base regressor "
      "along the run), evaluations, seconds, backend, the series' coefficients a and b (r x K, "
      "rad/s) and offset (r, rad), q0 and qd0 (n: the start), min_q, max_q and peak_speed (n) "
      "and peak_torque and torque_limit (r), in SI units. With `out` (a path) the scenario is "
      "also written there, its robot: relative to that folder as the command writes it; without, "
      "nothing is written and robot: is relative to the current folder. The keywords are the "
      "command's flags. ValueError for an option out of range or when no run within the limits "
      "is found; SpecError for a bad spec.");
}

}  // namespace underact::python
