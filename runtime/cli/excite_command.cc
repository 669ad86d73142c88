#include "runtime/cli/excite_command.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iterator>
#include <limits>

#include "description/robot_description.h"
#include "description/units.h"
#include "runtime/cli/cli_error.h"
#include "runtime/ident/excitation.h"
#include "runtime/io/write_file.h"
#include "runtime/model/params.h"

namespace underact::cli {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

bool prismatic(const description::RobotSpec& spec, int i) {
  return spec.spatial && spec.joints[i].spatial.type == description::JointType::prismatic;
}

// A joint coordinate in the scenario's unit: degrees, or metres for a prismatic joint.
double scenario_unit(const description::RobotSpec& spec, int i, double si) {
  return prismatic(spec, i) ? si : si * kDegPerRad;
}

std::string numbers(const Eigen::VectorXd& v) {
  std::string s;
  for (Eigen::Index i = 0; i < v.size(); ++i) s += fmt::format("{}{:.10g}", i ? ", " : "", v[i]);
  return s;
}

void check_positive(const char* flag, double v, double max) {
  if (!(v > 0) || !(v <= max))
    throw UsageError(fmt::format("{}: {} is not in (0, {:g}]", flag, v, max));
}

ident::ExcitationOptions excitation_options(const ExciteOptions& in,
                                            const description::RobotSpec& spec) {
  const int n = spec.dof();
  check_positive("--duration", in.duration, 1e4);
  check_positive("--base-frequency", in.base_hz, 100.0);
  check_positive("--max-speed", in.max_speed, 1e3);
  check_positive("--max-passive-speed", in.max_passive_speed, 1e3);
  check_positive("--max-torque", in.max_torque, description::kMaxTorque);
  check_positive("--range-deg", in.range_deg, 180.0);
  check_positive("--kp", in.kp, 1e9);
  check_positive("--kd", in.kd, 1e9);
  if (in.harmonics < 1 || in.harmonics > control::Reference::kMaxHarmonics)
    throw UsageError(fmt::format("--harmonics: {} is not in [1, {}]", in.harmonics,
                                 control::Reference::kMaxHarmonics));
  if (in.restarts < 1 || in.restarts > 1000)
    throw UsageError(fmt::format("--restarts: {} is not in [1, 1000]", in.restarts));
  if (in.iterations < 0 || in.iterations > 100000)
    throw UsageError(fmt::format("--iterations: {} is not in [0, 100000]", in.iterations));
  if (!(in.seed >= 0) || in.seed > 9007199254740992.0 || in.seed != std::floor(in.seed))
    throw UsageError(fmt::format("--seed: {} is not a whole number >= 0", in.seed));
  if (!in.initial_deg.empty() && static_cast<int>(in.initial_deg.size()) != n)
    throw UsageError(fmt::format("--initial-deg: {} values, robot '{}' has {} joints",
                                 in.initial_deg.size(), spec.name, n));
  ident::ExcitationOptions o;
  o.duration = in.duration;
  o.harmonics = in.harmonics;
  o.base_hz = in.base_hz;
  o.seed = static_cast<std::uint64_t>(in.seed);
  o.restarts = in.restarts;
  o.iterations = in.iterations;
  const std::vector<int> act = spec.actuated_joints();
  const int r = static_cast<int>(act.size());
  o.offset.resize(r);
  o.passive_initial.resize(n - r);
  o.lower = Eigen::VectorXd::Constant(n, -kInfinity);
  o.upper = Eigen::VectorXd::Constant(n, kInfinity);
  o.speed.resize(n);
  o.torque.resize(r);
  o.viscous.resize(n);
  o.coulomb.resize(n);
  int k = 0, m = 0;
  for (int i = 0; i < n; ++i) {
    const description::JointSpec& j = spec.joints[i];
    const double unit = prismatic(spec, i) ? 1.0 : kRadPerDeg;
    // The start: --initial-deg, else the middle of the joint's limits, else 0.
    double start = j.limits ? 0.5 * ((*j.limits)[0] + (*j.limits)[1]) : 0.0;
    if (!in.initial_deg.empty()) start = unit * in.initial_deg[static_cast<std::size_t>(i)];
    if (j.limits) {
      if (start < (*j.limits)[0] || start > (*j.limits)[1])
        throw UsageError(
            fmt::format("--initial-deg: joint '{}' starts outside its limits", j.name));
      o.lower[i] = (*j.limits)[0];
      o.upper[i] = (*j.limits)[1];
    } else if (j.actuated) {  // an actuated joint without limits: --range-deg about its offset
      o.lower[i] = start - unit * in.range_deg;
      o.upper[i] = start + unit * in.range_deg;
    }
    o.speed[i] = j.actuated ? in.max_speed : in.max_passive_speed;
    o.viscous[i] = j.friction.viscous;
    o.coulomb[i] = j.friction.coulomb;
    if (j.actuated) {
      o.offset[k] = start;
      o.torque[k++] = j.torque_limit ? *j.torque_limit : in.max_torque;
    } else {
      o.passive_initial[m++] = start;
    }
  }
  return o;
}

std::string scenario_yaml(const description::RobotSpec& spec, const ExciteOptions& in,
                          const ident::Excitation& e, const std::string& robot_path) {
  const int n = spec.dof();
  const std::vector<int> act = spec.actuated_joints();
  Eigen::VectorXd q0(n), qd0(n);
  for (int i = 0; i < n; ++i) {
    q0[i] = scenario_unit(spec, i, e.q0[i]);
    qd0[i] = scenario_unit(spec, i, e.qd0[i]);
  }
  std::string s = fmt::format(
      "# An exciting run of {} for identification, written by underact excite\n"
      "# (docs/identification.md): each actuated joint on a finite Fourier series optimised for\n"
      "# the condition number of the base regressor, {:.6g} on the model (seed {}), every passive\n"
      "# joint free. Run it with underact simulate; identify from its trajectory.csv.\n"
      "name: excite-{}\n"
      "robot: {}\n"
      "duration_s: {}\n"
      "control_period_s: 0.001\n"
      "initial_deg: [{}]\n"
      "initial_velocity_deg_s: [{}]\n"
      "controller:\n"
      "  type: trajectory\n"
      "  reference:\n",
      spec.name, e.condition, in.seed, spec.name, robot_path, in.duration, numbers(q0),
      numbers(qd0));
  for (int k = 0; k < static_cast<int>(act.size()); ++k) {
    const int i = act[k];
    s += fmt::format(
        "    - fourier:   # {}\n"
        "        base_frequency_hz: {}\n"
        "        offset: {:.10g}\n"
        "        a: [{}]\n"
        "        b: [{}]\n",
        spec.joints[i].name, in.base_hz, scenario_unit(spec, i, e.offset[k]),
        numbers(e.a.row(k).transpose() * (prismatic(spec, i) ? 1.0 : kDegPerRad)),
        numbers(e.b.row(k).transpose() * (prismatic(spec, i) ? 1.0 : kDegPerRad)));
  }
  s += fmt::format("  gains: {{kp: {}, kd: {}, ki: 0}}\n", in.kp, in.kd);
  return s;
}

}  // namespace

void run_excite(const ExciteOptions& options, std::ostream& out) {
  if (options.out.empty()) throw UsageError("excite: give --out FILE (the scenario to write)");
  const description::RobotSpec spec = description::load_robot_description(options.robot);
  if (spec.actuated_count() == 0)
    throw UsageError(fmt::format("excite: robot '{}' has no actuated joint", spec.name));
  const ident::ExcitationOptions o = excitation_options(options, spec);
  std::unique_ptr<model::ArmModel> model = model::make_model(spec, model::Params::from_spec(spec));
  if (!model->has_regressor())
    model = model::make_numeric_model(spec, model::Params::from_spec(spec));
  const auto start = std::chrono::steady_clock::now();
  const ident::Excitation e = ident::optimise_excitation(*model, o);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!e.feasible()) {
    using Limit = ident::Excitation::Limit;
    const int j = e.violated_joint;
    const char* kind = e.violated == Limit::torque  ? "torque"
                       : e.violated == Limit::speed ? "speed"
                                                    : "position";
    throw UsageError(fmt::format(
        "excite: no run of robot '{}' within its limits was found ({} starts; the best exceeds "
        "joint '{}''s {} limit by {:.3g} of it): raise --max-speed, --max-passive-speed, "
        "--max-torque or --range-deg, or lower --harmonics",
        spec.name, options.restarts, j >= 0 ? spec.joints[j].name : "?", kind, e.violation));
  }
  namespace fs = std::filesystem;
  const fs::path out_dir = fs::absolute(fs::path(options.out)).parent_path();
  // The spec relative to the scenario's folder where they share more than the root.
  const fs::path spec_path = fs::absolute(fs::path(spec.file)).lexically_normal();
  const auto top = [](const fs::path& p) { return *std::next(p.begin()); };
  const std::string robot_path = std::distance(spec_path.begin(), spec_path.end()) > 1 &&
                                         std::distance(out_dir.begin(), out_dir.end()) > 1 &&
                                         top(spec_path) == top(out_dir)
                                     ? fs::relative(spec_path, out_dir).generic_string()
                                     : spec_path.generic_string();
  const std::string text = scenario_yaml(spec, options, e, robot_path);
  try {
    io::write_atomically(options.out, [&](std::ostream& f) { f << text; });
  } catch (const std::runtime_error& err) {
    throw UsageError(fmt::format("--out: {}", err.what()));
  }
  out << fmt::format(
      "robot {} ({} model backend): {} harmonics at {} Hz per actuated joint over {} s\n"
      "condition number of the base regressor: {:.6g} ({} simulated runs, {:.2f} s)\n",
      spec.name, model->backend(), options.harmonics, options.base_hz, options.duration,
      e.condition, e.evaluations, seconds);
  for (int i = 0; i < spec.dof(); ++i) {
    const bool pr = prismatic(spec, i);
    out << fmt::format("  {:<10} range [{:.4g}, {:.4g}] {}, peak speed {:.4g} {}/s{}\n",
                       spec.joints[i].name, scenario_unit(spec, i, e.min_q[i]),
                       scenario_unit(spec, i, e.max_q[i]), pr ? "m" : "deg",
                       scenario_unit(spec, i, e.peak_speed[i]), pr ? "m" : "deg",
                       spec.joints[i].actuated ? "" : " (passive, free)");
  }
  const std::vector<int> act = spec.actuated_joints();
  for (int k = 0; k < static_cast<int>(act.size()); ++k)
    out << fmt::format("  {:<10} peak torque {:.4g} of {:.4g}\n", spec.joints[act[k]].name,
                       e.peak_torque[k], o.torque[k]);
  out << fmt::format("wrote {}\n", options.out);
}

}  // namespace underact::cli
