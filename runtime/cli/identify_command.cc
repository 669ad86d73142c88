#include "runtime/cli/identify_command.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>

#include "description/robot_description.h"
#include "runtime/cli/cli_error.h"
#include "runtime/cli/out_dir.h"
#include "runtime/cli/sweep_command.h"
#include "runtime/ident/consistent_parameters.h"
#include "runtime/ident/identification.h"
#include "runtime/io/write_file.h"
#include "runtime/model/regressor.h"
#include "runtime/report/identification_figure.h"

namespace underact::cli {

namespace {

// Link i's mass, COM and inertia (about the COM) of `p` into the map `link`: spatial {mass,
// com: [x, y, z], inertia: {ixx, ...}}, planar {mass, inertia, com: [along, across]} (`across`
// false: com the number along the link).
void set_inertial(YAML::Node& link, const model::Params& p, int i, bool across) {
  link["mass"] = p.mass[i];
  if (p.spatial()) {
    link["com"] = std::vector<double>{p.com3(0, i), p.com3(1, i), p.com3(2, i)};
    YAML::Node I;
    const char* keys[] = {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"};
    for (int k = 0; k < 6; ++k) I[keys[k]] = p.inertia3(k, i);
    link["inertia"] = I;
  } else {
    link["inertia"] = p.inertia[i];
    if (across)
      link["com"] = std::vector<double>{p.com[i], p.com_across[i]};
    else
      link["com"] = p.com[i];
  }
  link["com"].SetStyle(YAML::EmitterStyle::Flow);
}

// The spec's YAML with each link's mass, COM and inertia replaced by `full`'s, and the friction
// in a comment (a scenario's `friction:` holds it). A planar arm without across offsets of the
// COM keeps none (its first moments across the links, near zero, taken as zero).
std::string identified_spec_yaml(const description::RobotSpec& spec,
                                 const ident::ConsistentParameters& full,
                                 const std::vector<std::string>& logs) {
  YAML::Node doc = YAML::LoadFile(spec.file);
  for (int i = 0; i < spec.dof(); ++i) {
    YAML::Node link = doc["joints"][i]["link"];
    set_inertial(link, full.params, i, spec.has_com_across());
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

// A URDF overlay (docs/spec.md, "Overlay") naming the robot's URDF, its `joints:` each link's
// identified mass, COM and inertia (about the COM) and the joint's identified friction: the
// robot's own overlay with them replaced, or a new one for a bare URDF. `out` anchors the
// relative path of `urdf:`.
std::string identified_overlay_yaml(const description::RobotSpec& spec,
                                    const ident::ConsistentParameters& full,
                                    const std::vector<std::string>& logs, const std::string& out) {
  namespace fs = std::filesystem;
  const bool overlay = spec.sources.size() > 1;
  YAML::Node doc = overlay ? YAML::LoadFile(spec.sources.front()) : YAML::Node();
  const fs::path urdf = fs::absolute(fs::path(spec.sources.back()));
  doc["urdf"] = fs::relative(urdf, fs::absolute(fs::path(out)).parent_path()).generic_string();
  YAML::Node joints;
  for (int i = 0; i < spec.dof(); ++i) {
    YAML::Node link;
    set_inertial(link, full.params, i, true);
    link["inertia"].SetStyle(YAML::EmitterStyle::Flow);
    YAML::Node friction;
    friction["viscous"] = full.viscous[i];
    friction["coulomb"] = full.coulomb[i];
    friction.SetStyle(YAML::EmitterStyle::Flow);
    joints[spec.joints[i].name]["link"] = link;
    joints[spec.joints[i].name]["friction"] = friction;
  }
  doc["joints"] = joints;
  YAML::Emitter e;
  e.SetDoublePrecision(10);
  e << doc;
  return fmt::format(
             "# {} identified by underact identify from {}: an overlay of its URDF whose joints\n"
             "# replace each link's mass, COM and inertia by a full, physically consistent set\n"
             "# reproducing the base parameters, and the joints' friction by the identified\n"
             "# (docs/identification.md).\n",
             spec.name, fmt::join(logs, ", ")) +
         e.c_str() + "\n";
}

bool is_yaml_spec(const description::RobotSpec& spec) {
  const std::string ext = std::filesystem::path(spec.file).extension().string();
  return (ext == ".yaml" || ext == ".yml") && spec.sources.size() <= 1;
}

// --figure's file: a .png (the pngcairo terminal) in a writable folder, not a folder itself.
void check_figure(const std::string& figure) {
  if (std::filesystem::path(figure).extension() != ".png")
    throw UsageError(
        fmt::format("--figure: '{}' is not a .png file (the figure is drawn as PNG)", figure));
  check_out_file(figure, "--figure");
}

// --truth's robot: a description of the spec's joints (names, actuated and passive alike).
description::RobotSpec load_truth(const std::string& file, const description::RobotSpec& spec) {
  description::RobotSpec truth;
  try {
    truth = description::load_robot_description(file);
  } catch (const description::SpecError& e) {
    throw UsageError(fmt::format("--truth: {}", e.what()));
  }
  bool same = truth.dof() == spec.dof() && truth.spatial == spec.spatial;
  for (int i = 0; same && i < spec.dof(); ++i)
    same = truth.joints[i].name == spec.joints[i].name &&
           truth.joints[i].actuated == spec.joints[i].actuated;
  if (!same) {
    auto joints = [](const description::RobotSpec& r) {
      std::string s;
      for (const auto& j : r.joints)
        s += fmt::format("{}{}{}", s.empty() ? "" : ", ", j.name, j.actuated ? "" : " (passive)");
      return s;
    };
    throw UsageError(fmt::format(
        "--truth: '{}' is robot '{}' of joints {}; robot '{}' has {}: the truth needs the same",
        file, truth.name, joints(truth), spec.name, joints(spec)));
  }
  return truth;
}

// The figure of --figure: the torques predicted on `shown` against its logged ones, per actuated
// joint, and the base parameters against the truth's (the same base-parameter map applied to
// the truth's parameters) or the spec's.
void draw_figure(const IdentifyOptions& options, const description::RobotSpec& spec,
                 const std::optional<description::RobotSpec>& truth, model::ArmModel& model,
                 const ident::Identification& id, const ident::LogSamples& shown,
                 const ident::IdentificationOptions& o) {
  report::IdentificationFigureData d;
  d.robot = spec.name;
  d.log = std::filesystem::path(shown.file).filename().string();
  const ident::TorquePrediction p = ident::predicted_torques(model, id.base, id.estimate, shown, o);
  d.t.assign(p.t.data(), p.t.data() + p.t.size());
  for (int i = 0; i < spec.dof(); ++i) {
    if (!spec.joints[i].actuated) continue;
    report::TorqueTrace j{spec.joints[i].name, {}, {}};
    for (Eigen::Index k = 0; k < p.t.size(); ++k) {
      j.logged.push_back(p.logged(k, i));
      j.predicted.push_back(p.predicted(k, i));
    }
    d.torques.push_back(std::move(j));
  }
  Eigen::VectorXd reference = id.prior;
  if (truth) {
    const auto [viscous, coulomb] = ident::spec_friction(*truth);
    reference =
        id.base.of(model::parameter_vector(model::Params::from_spec(*truth), viscous, coulomb));
    d.reference_label = "truth";
  }
  d.names = id.names;
  for (Eigen::Index k = 0; k < id.estimate.size(); ++k) {
    d.estimate.push_back(id.estimate[k]);
    d.deviation.push_back(id.deviation[k]);
    d.reference.push_back(reference[k]);
  }
  d.source = "underact identify --figure";
  report::draw_png(options.figure, [&](const std::filesystem::path& dir) {
    return report::identification_figure(d, dir);
  });
}

}  // namespace

void run_identify(const IdentifyOptions& options, std::ostream& out) {
  if (options.logs.empty()) throw UsageError("identify: give at least one --log");
  if (!(options.cutoff_hz >= 0) || !std::isfinite(options.cutoff_hz))
    throw UsageError(fmt::format("--cutoff: {} is not a frequency >= 0 (Hz)", options.cutoff_hz));
  if (!(options.min_speed >= 0) || !std::isfinite(options.min_speed))
    throw UsageError(fmt::format("--min-speed: {} is not a speed >= 0", options.min_speed));
  if (!options.truth.empty() && options.figure.empty())
    throw UsageError(fmt::format(
        "--truth: {}: the reference of --figure's parameters; give --figure FILE.png too",
        options.truth));
  if (!options.figure.empty()) {
    check_figure(options.figure);
    check_gnuplot("gnuplot", "--figure needs");  // before the work, not after
  }
  const description::RobotSpec spec = description::load_robot_description(options.robot);
  const std::optional<description::RobotSpec> truth =
      options.truth.empty()
          ? std::nullopt
          : std::optional<description::RobotSpec>(load_truth(options.truth, spec));
  const model::Backend backend = parse_backend(options.backend);
  // The arm as the logs ran it: the spec under --gravity where given (the regressor's gravity
  // columns and so the base parameters depend on it). --out writes the spec's own gravity.
  description::RobotSpec run;
  try {
    run = ident::spec_under_gravity(spec, options.gravity);
  } catch (const std::invalid_argument& e) {
    throw UsageError(fmt::format("--gravity: {}", e.what()));
  }
  std::unique_ptr<model::ArmModel> model =
      model::make_model(run, model::Params::from_spec(run), backend);
  if (!model->has_regressor()) {
    if (backend == model::Backend::generated)
      throw UsageError(fmt::format(
          "--backend generated: the kernels of robot '{}' have no regressor (underact-gen "
          "--regressor)",
          spec.name));
    model = model::make_numeric_model(run, model::Params::from_spec(run));
  }
  ident::IdentificationOptions o;
  o.cutoff_hz = options.cutoff_hz;
  o.min_speed = options.min_speed;
  try {
    std::vector<ident::LogSamples> logs;
    const std::vector<std::string> columns =
        ident::log_columns_read(spec);  // the others may be NaN
    for (const std::string& f : options.logs)
      logs.push_back(ident::log_samples(io::read_csv(f, columns), spec));
    std::optional<ident::LogSamples> validation;
    if (!options.validate.empty())
      validation = ident::log_samples(io::read_csv(options.validate, columns), spec);
    const int n = spec.dof();
    const auto [viscous, coulomb] = ident::spec_friction(spec);  // the prior's
    const ident::Identification id =
        ident::identify(*model, logs, validation ? &*validation : nullptr, o, viscous, coulomb);
    out << fmt::format(
        "robot {} (n = {}, {} backend): {} log{}, {} samples, {} rows ({} of braked passive "
        "joints and {} slower than {} dropped)\n",
        spec.name, n, model->backend(), logs.size(), logs.size() == 1 ? "" : "s", id.samples,
        id.rows, id.braked_rows, id.slow_rows, options.min_speed);
    std::int64_t missed = 0;
    std::size_t pieces = 0;
    for (const ident::LogSamples& l : logs) {
      missed += l.missed;
      pieces += l.pieces.size();
    }
    if (missed > 0)
      out << fmt::format(
          "{} samples missed (t steps by whole periods): the logs cut into {} uniform pieces, "
          "each filtered alone; {} samples of pieces too short for the filter left out\n",
          missed, pieces, id.short_samples);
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
      const ident::ConsistentParameters full = ident::consistent_parameters(
          id.base, id.estimate, id.deviation, model::Params::from_spec(spec), viscous, coulomb);
      const std::string text = is_yaml_spec(spec)
                                   ? identified_spec_yaml(spec, full, options.logs)
                                   : identified_overlay_yaml(spec, full, options.logs, options.out);
      try {
        io::write_atomically(options.out, [&](std::ostream& f) { f << text; });
      } catch (const std::runtime_error& e) {
        throw UsageError(fmt::format("--out: {}", e.what()));
      }
      out << fmt::format(
          "wrote {}: a full, physically consistent parameter set ({} Levenberg-Marquardt "
          "iterations; the base parameters reproduced within {:.3g} of their deviations)\n",
          options.out, full.iterations, full.base_residual);
      if (!full.converged)
        out << fmt::format(
            "warning: Levenberg-Marquardt stopped at its cap of {} iterations before converging: "
            "the set is physically consistent but may not be the nearest one\n",
            ident::kMaxConsistentIterations);
    }
    if (!options.figure.empty()) {
      const ident::LogSamples& shown = validation ? *validation : logs.front();
      draw_figure(options, spec, truth, *model, id, shown, o);
      out << fmt::format(
          "wrote {}: the torques on {}, logged and predicted; the base parameters against the {} "
          "({}), in % of its values with ±2 standard deviations\n",
          options.figure, shown.file, truth ? "truth" : "spec", truth ? truth->file : spec.file);
    }
  } catch (const io::CsvError& e) {
    throw UsageError(e.what());
  } catch (const ident::IdentificationError& e) {
    throw UsageError(e.what());
  }
}

}  // namespace underact::cli
