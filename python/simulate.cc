#include "python/simulate.h"

#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <yaml-cpp/yaml.h>

#include <memory>

#include "python/robot.h"
#include "runtime/sim/scenario.h"
#include "runtime/sim/simulation.h"

namespace underact::python {

namespace {

/// The name a dict is given in messages; its relative paths (robot:, match_peak_torque:) are
/// relative to the current folder.
constexpr const char* kDictFile = "<dict>";

bool is_path_like(const py::handle& v) {
  return py::isinstance(v, py::module_::import("os").attr("PathLike"));
}

void emit(YAML::Emitter& out, const py::handle& v, const std::string& path) {
  if (v.is_none()) {
    out << YAML::Null;
  } else if (py::isinstance<py::bool_>(v)) {
    out << (v.cast<bool>() ? "true" : "false");
  } else if (py::isinstance<py::str>(v)) {
    out << YAML::DoubleQuoted << v.cast<std::string>();
  } else if (is_path_like(v)) {
    out << YAML::DoubleQuoted << fs_path(v);
  } else if (py::isinstance<py::dict>(v)) {
    out << YAML::BeginMap;
    for (const auto& [key, value] : v.cast<py::dict>()) {
      if (!py::isinstance<py::str>(key))
        throw py::type_error(fmt::format("scenario{}: keys must be str, got {}", path,
                                         py::repr(key).cast<std::string>()));
      const std::string k = key.cast<std::string>();
      out << YAML::Key << k << YAML::Value;
      emit(out, value, fmt::format("{}['{}']", path, k));
    }
    out << YAML::EndMap;
  } else if (py::hasattr(v, "tolist") && !py::isinstance<py::float_>(v)) {
    emit(out, v.attr("tolist")(), path);  // NumPy arrays and scalars
  } else if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v)) {
    out << YAML::Flow << YAML::BeginSeq;
    int i = 0;
    for (const py::handle& item : v) emit(out, item, fmt::format("{}[{}]", path, i++));
    out << YAML::EndSeq;
  } else if (py::isinstance<py::int_>(v)) {
    out << py::str(v).cast<std::string>();
  } else if (py::isinstance<py::float_>(v)) {
    out << py::repr(v).cast<std::string>();  // shortest text that reads back the same: 1.0, 1e-05
  } else {
    throw py::type_error(fmt::format("scenario{}: cannot write a {} as YAML", path,
                                     py::type::handle_of(v).attr("__name__").cast<std::string>()));
  }
}

/// The trajectory as (columns, values): values[c] is column c over the logged rows.
py::tuple trajectory(const sim::TrajectoryLog& log) {
  const auto used = log.used();
  py::array_t<double> values(
      {static_cast<py::ssize_t>(used.cols()), static_cast<py::ssize_t>(used.rows())});
  // Row-major (columns x rows) is the column-major layout of used(): one copy.
  Eigen::Map<Eigen::MatrixXd>(values.mutable_data(), used.rows(), used.cols()) = used;
  return py::make_tuple(py::cast(log.columns), values);
}

}  // namespace

std::string to_yaml(const py::handle& value) {
  if (!py::isinstance<py::dict>(value))
    throw py::type_error("scenario: expected a dict in the scenario schema");
  YAML::Emitter out;
  emit(out, value, "");
  return std::string(out.c_str()) + "\n";
}

py::object to_python(const io::Json& j) {
  return py::module_::import("json").attr("loads")(io::dump(j));
}

void bind_simulate(py::module_& m) {
  m.def("to_yaml", &to_yaml, py::arg("scenario"),
        "The YAML text simulate() parses for a scenario dict (its errors' LINE:COL point into "
        "it).");
  m.def(
      "_simulate",
      [](const py::object& scenario, const py::object& backend) {
        const model::Backend b = parse_backend(backend);
        sim::Scenario sc = py::isinstance<py::dict>(scenario)
                               ? sim::parse_scenario(to_yaml(scenario), kDictFile)
                               : sim::load_scenario(fs_path(scenario));
        sc.backend = b;
        std::unique_ptr<sim::Simulation> run;
        {
          py::gil_scoped_release release;
          run = sim::run_scenario(sc);
        }
        return py::make_tuple(trajectory(run->trajectory()),
                              to_python(sim::to_json(run->summary())));
      },
      py::arg("scenario"), py::arg("backend") = py::none(),
      "Runs a scenario (a path, or a dict in the scenario schema); returns ((columns, values), "
      "summary). underact.simulate wraps it.");
}

}  // namespace underact::python
