#include "runtime/cli/identify_command.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "description/robot_description.h"
#include "runtime/cli/cli_error.h"
#include "runtime/io/write_file.h"
#include "runtime/model/consistent_parameters.h"
#include "runtime/model/identification.h"

namespace underact::cli {

namespace {

// The spec's YAML with each link's mass, COM and inertia replaced by `full`'s, and the friction
// in a comment (a scenario's `friction:` holds it). A planar arm without across offsets of the
// COM keeps none (its first moments across the links, near zero, taken as zero).
std::string identified_spec_yaml(const description::RobotSpec& spec,
                                 const ConsistentParameters& full,
                                 const std::vector<std::string>& logs) {
  YAML::Node doc = YAML::LoadFile(spec.file);
  const Params& p = full.params;
  for (int i = 0; i < spec.dof(); ++i) {
    YAML::Node link = doc["joints"][i]["link"];
    link["mass"] = p.mass[i];
    if (p.spatial()) {
      link["com"] = std::vector<double>{p.com3(0, i), p.com3(1, i), p.com3(2, i)};
      YAML::Node I;
      const char* keys[] = {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"};
      for (int k = 0; k < 6; ++k) I[keys[k]] = p.inertia3(k, i);
      link["inertia"] = I;
    } else {
      link["inertia"] = p.inertia[i];
      if (spec.has_com_across())
        link["com"] = std::vector<double>{p.com[i], p.com_across[i]};
      else
        link["com"] = p.com[i];
    }
    link["com"].SetStyle(YAML::EmitterStyle::Flow);
    link.SetStyle(YAML::EmitterStyle::Flow);
  }
  YAML::Emitter e;
  e.SetDoublePrecision(10);
  e << doc;
  std::string head = fmt::format(
      "# {} identified by underact identify from {}: its masses, COMs and inertias a full,\n"
      "# physically consistent set reproducing the base parameters (docs/identification.md).\n"
      "# The joints' friction (a scenario's friction:), per joint:\n#   viscous: [",
      spec.name, fmt::join(logs, ", "));
  for (int i = 0; i < spec.dof(); ++i)
    head += fmt::format("{}{:.6g}", i ? ", " : "", full.viscous[i]);
  head += "]\n#   coulomb: [";
  for (int i = 0; i < spec.dof(); ++i)
    head += fmt::format("{}{:.6g}", i ? ", " : "", full.coulomb[i]);
  return head + "]\n" + e.c_str() + "\n";
}

}  // namespace

void run_identify(const IdentifyOptions& options, std::ostream& out) {
  if (options.logs.empty()) throw UsageError("identify: give at least one --log");
  if (!(options.cutoff_hz >= 0) || !std::isfinite(options.cutoff_hz))
    throw UsageError(fmt::format("--cutoff: {} is not a frequency >= 0 (Hz)", options.cutoff_hz));
  if (!(options.min_speed >= 0) || !std::isfinite(options.min_speed))
    throw UsageError(fmt::format("--min-speed: {} is not a speed >= 0", options.min_speed));
  const description::RobotSpec spec = description::load_robot_description(options.robot);
  if (!options.out.empty()) {
    const std::string ext = std::filesystem::path(spec.file).extension().string();
    if (ext != ".yaml" && ext != ".yml")
      throw UsageError(
          fmt::format("--out: robot '{}' is a URDF ('{}'): the identified spec is "
                      "written for YAML specs only",
                      spec.name, spec.file));
    if (YAML::LoadFile(spec.file)["urdf"])
      throw UsageError(
          fmt::format("--out: '{}' is a URDF overlay: the identified spec is written "
                      "for YAML specs only",
                      spec.file));
  }
  const Backend backend = parse_backend(options.backend);
  std::unique_ptr<ArmModel> model = make_model(spec, Params::from_spec(spec), backend);
  if (!model->has_regressor()) {
    if (backend == Backend::generated)
      throw UsageError(fmt::format(
          "--backend generated: the kernels of robot '{}' have no regressor (underact-gen "
          "--regressor)",
          spec.name));
    model = make_numeric_model(spec, Params::from_spec(spec));
  }
  IdentificationOptions o;
  o.cutoff_hz = options.cutoff_hz;
  o.min_speed = options.min_speed;
  try {
    std::vector<LogSamples> logs;
    for (const std::string& f : options.logs) logs.push_back(log_samples(io::read_csv(f), spec));
    std::optional<LogSamples> validation;
    if (!options.validate.empty()) validation = log_samples(io::read_csv(options.validate), spec);
    const int n = spec.dof();
    const Identification id = identify(*model, logs, validation ? &*validation : nullptr, o,
                                       Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n));
    out << fmt::format(
        "robot {} (n = {}, {} backend): {} log{}, {} samples, {} rows ({} of braked passive "
        "joints and {} slower than {} dropped)\n",
        spec.name, n, model->backend(), logs.size(), logs.size() == 1 ? "" : "s", id.samples,
        id.rows, id.braked_rows, id.slow_rows, options.min_speed);
    out << (options.cutoff_hz > 0
                ? fmt::format("filter: zero-phase (second-order Butterworth forward and "
                              "backward), cutoff {} Hz, sampling {:.6g} Hz\n",
                              options.cutoff_hz, 1.0 / logs.front().dt)
                : std::string("filter: none\n"));
    out << fmt::format("condition number of the weighted base regressor: {:.6g}\n", id.condition);
    std::size_t width = 14;
    for (const std::string& s : id.names) width = std::max(width, s.size());
    out << fmt::format("{} base parameters of {} (SI units):\n", id.names.size(), id.base.columns);
    out << fmt::format("  {:<{}}  {:>13}  {:>11}  {:>13}\n", "parameter", width, "estimate",
                       "std dev", "spec");
    for (std::size_t j = 0; j < id.names.size(); ++j) {
      const auto k = static_cast<Eigen::Index>(j);
      out << fmt::format("  {:<{}}  {:>13.6g}  {:>11.3g}  {:>13.6g}\n", id.names[j], width,
                         id.estimate[k], id.deviation[k], id.prior[k]);
    }
    if (validation)
      out << fmt::format("validation ({}): relative torque error {:.4g} ({:.3g} %)\n",
                         options.validate, id.validation_error, 100.0 * id.validation_error);
    if (!options.out.empty()) {
      const ConsistentParameters full =
          consistent_parameters(id.base, id.estimate, id.deviation, Params::from_spec(spec),
                                Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n));
      const std::string text = identified_spec_yaml(spec, full, options.logs);
      try {
        io::write_atomically(options.out, [&](std::ostream& f) { f << text; });
      } catch (const std::runtime_error& e) {
        throw UsageError(fmt::format("--out: {}", e.what()));
      }
      out << fmt::format(
          "wrote {}: a full, physically consistent parameter set ({} Levenberg-Marquardt "
          "iterations; the base parameters reproduced within {:.3g} of their deviations)\n",
          options.out, full.iterations, full.base_residual);
    }
  } catch (const io::CsvError& e) {
    throw UsageError(e.what());
  } catch (const IdentificationError& e) {
    throw UsageError(e.what());
  }
}

}  // namespace underact::cli
