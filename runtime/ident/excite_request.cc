#include "runtime/ident/excite_request.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iterator>
#include <limits>
#include <memory>

#include "description/units.h"
#include "runtime/control/references.h"
#include "runtime/ident/identification.h"
#include "runtime/model/params.h"

namespace underact::ident {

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

struct Checker {
  OptionStyle style;
  void positive(const char* name, double v, double max) const {
    if (!(v > 0) || !(v <= max))
      throw ExciteRequestError(
          fmt::format("{}: {} is not in (0, {:g}]", option_name(name, style), v, max));
  }
  void whole(const char* name, int v, int lo, int hi) const {
    if (v < lo || v > hi)
      throw ExciteRequestError(
          fmt::format("{}: {} is not in [{}, {}]", option_name(name, style), v, lo, hi));
  }
};

// The scenario's `robot:`: the spec relative to the scenario's folder where they share more
// than the root, else absolute.
std::string robot_path(const description::RobotSpec& spec, const std::string& scenario_path) {
  namespace fs = std::filesystem;
  const fs::path out_dir = scenario_path.empty()
                               ? fs::current_path()
                               : fs::absolute(fs::path(scenario_path)).parent_path();
  const fs::path spec_path = fs::absolute(fs::path(spec.file)).lexically_normal();
  const auto top = [](const fs::path& p) { return *std::next(p.begin()); };
  return std::distance(spec_path.begin(), spec_path.end()) > 1 &&
                 std::distance(out_dir.begin(), out_dir.end()) > 1 && top(spec_path) == top(out_dir)
             ? fs::relative(spec_path, out_dir).generic_string()
             : spec_path.generic_string();
}

std::string scenario_yaml(const description::RobotSpec& spec, const ExciteRequest& in,
                          const Excitation& e, const std::string& robot) {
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
      "# joint free. Run it with underact simulate (or underact uarm); identify from its log.\n{}"
      "name: excite-{}\n"
      "robot: {}\n{}"
      "duration_s: {}\n"
      "control_period_s: 0.001\n"
      "initial_deg: [{}]\n"
      "initial_velocity_deg_s: [{}]\n"
      "controller:\n"
      "  type: trajectory\n"
      "  reference:\n",
      spec.name, e.condition, in.seed,
      in.gravity.empty()
          ? ""
          : fmt::format("# Under this gravity, not the spec's: identify with --gravity {}.\n",
                        fmt::join(in.gravity, ",")),
      spec.name, robot,
      in.gravity.empty() ? "" : fmt::format("gravity: [{}]\n", fmt::join(in.gravity, ", ")),
      in.duration, numbers(q0), numbers(qd0));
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

std::string option_name(const char* name, OptionStyle style) {
  if (style == OptionStyle::flag) return std::string("--") + name;
  std::string s = name;
  for (char& c : s)
    if (c == '-') c = '_';
  return s;
}

ExcitationOptions excitation_options(const ExciteRequest& in, const description::RobotSpec& spec,
                                     OptionStyle style) {
  const int n = spec.dof();
  const Checker check{style};
  check.positive("duration", in.duration, 1e4);
  check.positive("base-frequency", in.base_hz, 100.0);
  check.positive("max-speed", in.max_speed, 1e3);
  check.positive("max-passive-speed", in.max_passive_speed, 1e3);
  check.positive("max-torque", in.max_torque, description::kMaxTorque);
  check.positive("range-deg", in.range_deg, 180.0);
  check.positive("kp", in.kp, 1e9);
  check.positive("kd", in.kd, 1e9);
  check.whole("harmonics", in.harmonics, 1, control::Reference::kMaxHarmonics);
  check.whole("restarts", in.restarts, 1, 1000);
  check.whole("iterations", in.iterations, 0, 100000);
  if (!(in.seed >= 0) || in.seed > 9007199254740992.0 || in.seed != std::floor(in.seed))
    throw ExciteRequestError(
        fmt::format("{}: {} is not a whole number >= 0", option_name("seed", style), in.seed));
  if (!in.initial_deg.empty() && static_cast<int>(in.initial_deg.size()) != n)
    throw ExciteRequestError(fmt::format("{}: {} values, robot '{}' has {} joints",
                                         option_name("initial-deg", style), in.initial_deg.size(),
                                         spec.name, n));
  ExcitationOptions o;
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
    // The start: initial-deg, else the middle of the joint's limits, else 0.
    double start = j.limits ? 0.5 * ((*j.limits)[0] + (*j.limits)[1]) : 0.0;
    if (!in.initial_deg.empty()) start = unit * in.initial_deg[static_cast<std::size_t>(i)];
    if (j.limits) {
      if (start < (*j.limits)[0] || start > (*j.limits)[1])
        throw ExciteRequestError(fmt::format("{}: joint '{}' starts outside its limits",
                                             option_name("initial-deg", style), j.name));
      o.lower[i] = (*j.limits)[0];
      o.upper[i] = (*j.limits)[1];
    } else if (j.actuated) {  // an actuated joint without limits: range-deg about its offset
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

ExciteResult excite(const description::RobotSpec& spec, const ExciteRequest& request,
                    OptionStyle style, const std::string& scenario_path) {
  if (spec.actuated_count() == 0)
    throw ExciteRequestError(fmt::format("excite: robot '{}' has no actuated joint", spec.name));
  ExciteResult res;
  description::RobotSpec run;  // the arm as the run will play: under the request's gravity
  try {
    run = spec_under_gravity(spec, request.gravity);
  } catch (const std::invalid_argument& e) {
    throw ExciteRequestError(fmt::format("{}: {}", option_name("gravity", style), e.what()));
  }
  res.options = excitation_options(request, run, style);
  std::unique_ptr<model::ArmModel> model = model::make_model(run, model::Params::from_spec(run));
  if (!model->has_regressor())
    model = model::make_numeric_model(run, model::Params::from_spec(run));
  res.backend = model->backend();
  const auto start = std::chrono::steady_clock::now();
  res.excitation = optimise_excitation(*model, res.options);
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const Excitation& e = res.excitation;
  if (!e.feasible()) {
    using Limit = Excitation::Limit;
    const int j = e.violated_joint;
    const char* kind = e.violated == Limit::torque  ? "torque"
                       : e.violated == Limit::speed ? "speed"
                                                    : "position";
    throw ExciteRequestError(fmt::format(
        "excite: no run of robot '{}' within its limits was found ({} starts; the best exceeds "
        "joint '{}''s {} limit by {:.3g} of it): raise {}, {}, {} or {}, or lower {}",
        spec.name, request.restarts, j >= 0 ? spec.joints[j].name : "?", kind, e.violation,
        option_name("max-speed", style), option_name("max-passive-speed", style),
        option_name("max-torque", style), option_name("range-deg", style),
        option_name("harmonics", style)));
  }
  res.scenario = scenario_yaml(spec, request, e, robot_path(spec, scenario_path));
  return res;
}

}  // namespace underact::ident
