#include "python/identify.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <optional>
#include <vector>

#include "description/robot_description.h"
#include "python/robot.h"
#include "runtime/ident/identification.h"

namespace underact::python {

void bind_identify(py::module_& m) {
  m.def(
      "identify",
      [](const py::object& robot, const std::vector<py::object>& logs, const py::object& validate,
         double cutoff_hz, double min_speed, const py::object& backend,
         const std::vector<double>& gravity) {
        description::RobotSpec spec;
        try {
          spec = ident::spec_under_gravity(description::load_robot_description(fs_path(robot)),
                                           gravity);
        } catch (const std::invalid_argument& e) {
          throw py::value_error(std::string("gravity: ") + e.what());
        }
        std::unique_ptr<model::ArmModel> model =
            model::make_model(spec, model::Params::from_spec(spec), parse_backend(backend));
        if (!model->has_regressor())
          model = model::make_numeric_model(spec, model::Params::from_spec(spec));
        ident::IdentificationOptions o;
        o.cutoff_hz = cutoff_hz;
        o.min_speed = min_speed;
        try {
          std::vector<ident::LogSamples> samples;
          const std::vector<std::string> columns =
              ident::log_columns_read(spec);  // others may be NaN
          for (const py::object& f : logs)
            samples.push_back(ident::log_samples(io::read_csv(fs_path(f), columns), spec));
          std::optional<ident::LogSamples> v;
          if (!validate.is_none())
            v = ident::log_samples(io::read_csv(fs_path(validate), columns), spec);
          const auto [viscous, coulomb] = ident::spec_friction(spec);  // the prior's
          ident::Identification id;
          {
            py::gil_scoped_release release;
            id = ident::identify(*model, samples, v ? &*v : nullptr, o, viscous, coulomb);
          }
          py::dict out;
          out["names"] = id.names;
          out["estimate"] = to_array(id.estimate);
          out["deviation"] = to_array(id.deviation);
          out["spec"] = to_array(id.prior);
          out["condition"] = id.condition;
          out["samples"] = id.samples;
          out["rows"] = id.rows;
          out["short_samples"] = id.short_samples;
          out["validation_error"] = id.validation_error;
          return out;
        } catch (const io::CsvError& e) {
          throw py::value_error(e.what());
        } catch (const ident::IdentificationError& e) {
          throw py::value_error(e.what());
        }
      },
      py::arg("robot"), py::arg("logs"), py::arg("validate") = py::none(),
      py::arg("cutoff_hz") = 20.0, py::arg("min_speed") = 0.05, py::arg("backend") = py::none(),
      py::arg("gravity") = std::vector<double>{},
      "The base parameters of the arm `robot` (a spec path) identified from `logs` (paths of "
      "trajectory.csv files of underact simulate, or underact uarm's logs), as `underact "
      "identify` (docs/identification.md): a dict with names (each base parameter's "
      "combination, 'zz1 + 0.0676 m2'), estimate, deviation (standard deviations), spec (the "
      "spec's own values), condition (of the weighted base regressor), samples, rows, "
      "short_samples (of pieces between missed samples too short for the filter, left out) and "
      "validation_error (NaN without `validate`). `gravity` (2 or 3 values) is the one the logs "
      "ran under, default the spec's. ValueError naming the file for a bad log.");
}

}  // namespace underact::python
