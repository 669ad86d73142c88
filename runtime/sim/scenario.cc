#include "runtime/sim/scenario.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include "description/robot_description.h"
#include "description/units.h"
#include "description/yaml_node.h"
#include "runtime/sim/random.h"
#include "runtime/sim/yaml_values.h"

namespace underact::sim {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Work and value limits (docs/cli.md, "Input files and limits"): each an error naming the key
// and the limit.
constexpr int kMaxSubsteps = 1000;
constexpr double kMaxRk4Steps = 1e9;
constexpr double kMaxLogValues = 1e8;  // 800 MB of doubles
constexpr double kMaxDelta = 100.0;
constexpr double kMaxSpeedDegS = 1e5;
constexpr double kMaxDelayPeriods = 1e5;

double gravity_value(const Node& n) { return n.as_bounded(description::kMaxGravity); }
double speed_deg_s(const Node& n) { return n.as_bounded(kMaxSpeedDegS); }
double torque_value(const Node& n) { return n.as_bounded(description::kMaxTorque); }
double torque_limit(const Node& n) { return n.as_positive(description::kMaxTorque); }

control::VscGains read_vsc_gains(const Node& n, int r) {
  n.expect_map({"gamma", "P", "eps"}, {});
  return {read_gain(n["gamma"], r), read_gain(n["P"], r),
          read_scalar_or_vector(n["eps"], r, positive)};
}

control::PidGains read_pid_gains(const Node& n, int r) {
  n.expect_map({"kp", "kd", "ki"}, {});
  return {read_gain(n["kp"], r), read_gain(n["kd"], r), read_gain(n["ki"], r, true)};
}

/// fourier: {base_frequency_hz, offset, a: [K], b: [K]} (references.h: Swevers et al. 1997),
/// offset in the coordinate's unit, a and b in its unit per second.
control::Reference read_fourier(const Node& s, double scale) {
  using control::Reference;
  s.expect_map({"base_frequency_hz", "offset", "a", "b"}, {});
  const Node a = s["a"], b = s["b"];
  a.expect_sequence();
  if (a.size() < 1 || a.size() > Reference::kMaxHarmonics)
    a.fail(
        fmt::format("expected 1 to {} coefficients, got {}", Reference::kMaxHarmonics, a.size()));
  b.expect_sequence(a.size());
  double ca[Reference::kMaxHarmonics], cb[Reference::kMaxHarmonics];
  for (int k = 0; k < a.size(); ++k) {
    ca[k] = scale * a.at(k).as_bounded(kMaxSpeedDegS);
    cb[k] = scale * b.at(k).as_bounded(kMaxSpeedDegS);
  }
  const double f = s["base_frequency_hz"].as_positive(1e3);
  return Reference::fourier(scale * s["offset"].as_double(), f, ca, cb, a.size());
}

/// One reference; `scale` converts the coordinate's YAML unit to SI (degrees to rad, or 1).
control::Reference read_reference(const Node& n, double scale) {
  using control::Reference;
  if (n.is_scalar()) return Reference::constant(scale * n.as_double());
  n.expect_map({}, {"sine", "step", "polynomial", "fourier"});
  int kinds = n.has("sine") + n.has("step") + n.has("polynomial") + n.has("fourier");
  if (kinds != 1)
    n.fail("expected a number or exactly one of 'sine', 'step', 'polynomial', 'fourier'");
  if (n.has("fourier")) return read_fourier(n["fourier"], scale);
  if (n.has("sine")) {
    const Node s = n["sine"];
    s.expect_map({"amplitude", "period_s"}, {"phase_deg", "offset"});
    const bool anchored = !s.has("offset");
    return Reference::sine(anchored ? 0.0 : scale * s["offset"].as_double(),
                           scale * s["amplitude"].as_double(), positive(s["period_s"]),
                           s.has("phase_deg") ? kRadPerDeg * s["phase_deg"].as_double() : 0.0,
                           anchored);
  }
  if (n.has("step")) {
    const Node s = n["step"];
    s.expect_map({"to", "at_s"}, {"from"});
    const bool anchored = !s.has("from");
    return Reference::step(anchored ? 0.0 : scale * s["from"].as_double(),
                           scale * s["to"].as_double(), s["at_s"].as_double(), anchored);
  }
  const Node s = n["polynomial"];
  s.expect_map({"coefficients"}, {"start_s", "duration_s"});
  const Node c = s["coefficients"];
  c.expect_sequence();
  if (c.size() < 1 || c.size() > Reference::kMaxCoefficients)
    c.fail(fmt::format("expected 1 to {} coefficients, got {}", Reference::kMaxCoefficients,
                       c.size()));
  double coeff[Reference::kMaxCoefficients];
  for (int k = 0; k < c.size(); ++k) coeff[k] = scale * c.at(k).as_double();
  return Reference::polynomial(coeff, c.size(), s.has("start_s") ? s["start_s"].as_double() : 0.0,
                               s.has("duration_s") ? positive(s["duration_s"]) : kInf);
}

JointFriction read_joint_friction(const Node& n) {
  n.expect_map({}, {"viscous", "coulomb", "static", "stribeck_rad_s"});
  JointFriction f;
  if (n.has("viscous")) f.viscous = n["viscous"].as_non_negative(description::kMaxFriction);
  if (n.has("coulomb")) f.coulomb = n["coulomb"].as_non_negative(description::kMaxFriction);
  if (n.has("static")) {
    const Node s = n["static"];
    f.breakaway = s.as_non_negative(description::kMaxFriction);
    if (f.breakaway < f.coulomb)
      s.fail(
          fmt::format("must be at least the Coulomb friction {}, got {}", f.coulomb, s.describe()));
  }
  if (n.has("stribeck_rad_s")) f.stribeck = positive(n["stribeck_rad_s"]);
  return f;
}

description::RobotSpec load_robot(const Node& n) {
  std::string text;
  const std::string path = n.read_named_file("robot spec", text);
  // A YAML spec, a URDF or a URDF overlay: its own errors name its own lines.
  return description::parse_robot_description(text, path);
}

Scenario read_scenario(const Node& root, bool allow_match);

std::shared_ptr<const Scenario> load_matched(const Node& n) {
  std::string text;
  const std::string path = n.read_named_file("scenario", text);
  return std::make_shared<const Scenario>(
      read_scenario(description::parse_yaml(text, path), false));
}

/// duration_s, control_period_s, substeps, log_every: the run's length and its work.
void read_timing(const Node& root, Scenario& sc) {
  sc.duration = positive(root["duration_s"]);
  if (root.has("control_period_s")) sc.period = positive(root["control_period_s"]);
  if (sc.duration < sc.period)
    root["duration_s"].fail(fmt::format("must be at least one control period ({} s), got {}",
                                        sc.period, root["duration_s"].describe()));
  if (sc.duration / sc.period > 1e8)
    root["duration_s"].fail(
        fmt::format("more than 1e8 control periods, got {}", root["duration_s"].describe()));
  if (root.has("substeps")) {
    const Node k = root["substeps"];
    sc.substeps = positive_int(k);
    if (sc.substeps > kMaxSubsteps)
      k.fail(fmt::format("must be at most {}, got {}", kMaxSubsteps, k.describe()));
  }
  if (sc.duration / sc.period * sc.substeps > kMaxRk4Steps)
    root["duration_s"].fail(fmt::format(
        "the run would take more than {:g} RK4 steps (control periods x substeps), got {}",
        kMaxRk4Steps, root["duration_s"].describe()));
  if (root.has("log_every")) sc.log_every = positive_int(root["log_every"]);
  // The log is preallocated: rows x columns at most kMaxLogValues. 6n + 4 bounds the columns
  // (t, q, qdot, tau, s, brake, hold, x y phi, ref: simulation.cc).
  const int n = sc.robot.dof();
  if ((sc.duration / sc.period / sc.log_every + 2) * (6.0 * n + 4) > kMaxLogValues)
    root["duration_s"].fail(fmt::format(
        "would log more than {:g} values (trajectory rows x {} columns at most), got {}; raise "
        "log_every",
        kMaxLogValues, 6 * n + 4, root["duration_s"].describe()));
}

/// friction, friction_smoothing_rad_s: the spec's per joint, unless the scenario gives one map
/// (all joints) or n maps.
void read_friction(const Node& root, Scenario& sc) {
  const int n = sc.robot.dof();
  for (const auto& j : sc.robot.joints)
    sc.friction.joints.push_back({j.friction.viscous, j.friction.coulomb, 0.0, 0.01});
  if (root.has("friction")) {
    const Node f = root["friction"];
    if (f.is_sequence()) {
      f.expect_sequence(n);
      for (int i = 0; i < n; ++i) sc.friction.joints[i] = read_joint_friction(f.at(i));
    } else {
      const JointFriction all = read_joint_friction(f);
      for (auto& j : sc.friction.joints) j = all;
    }
  }
  if (root.has("friction_smoothing_rad_s"))
    sc.friction.smoothing = positive(root["friction_smoothing_rad_s"]);
}

/// torque_limit: the spec's per actuated joint unless the scenario gives one.
void read_torque_limit(const Node& root, Scenario& sc) {
  const int r = sc.robot.actuated_count();
  sc.torque_limit = Eigen::VectorXd::Constant(r, kInf);
  const std::vector<int> act = sc.robot.actuated_joints();
  for (int k = 0; k < r; ++k)
    if (sc.robot.joints[act[k]].torque_limit)
      sc.torque_limit[k] = *sc.robot.joints[act[k]].torque_limit;
  if (root.has("torque_limit"))
    sc.torque_limit = read_scalar_or_vector(root["torque_limit"], r, torque_limit);
}

/// disturbance: {torque, sine, tilt}.
void read_disturbance(const Node& root, Scenario& sc) {
  const int n = sc.robot.dof();
  sc.disturbance = Disturbance::none(n);
  if (!root.has("disturbance")) return;
  const Node d = root["disturbance"];
  d.expect_map({}, {"torque", "sine", "tilt"});
  if (d.has("torque")) sc.disturbance.constant = read_vector(d["torque"], n, 1.0, torque_value);
  if (d.has("sine")) {
    const Node s = d["sine"];
    s.expect_map({"amplitude", "period_s"}, {"phase_deg"});
    sc.disturbance.sine_amplitude = read_vector(s["amplitude"], n, 1.0, torque_value);
    sc.disturbance.sine_period = positive(s["period_s"]);
    if (s.has("phase_deg")) sc.disturbance.sine_phase = kRadPerDeg * s["phase_deg"].as_double();
  }
  if (d.has("tilt")) {
    const Node t = d["tilt"];
    if (sc.robot.spatial)
      t.fail_at_key(
          "a tilt of the plane is a planar arm's disturbance; give a spatial arm's "
          "gravity as its 3-vector (`gravity: [x, y, z]`)");
    t.expect_map({"angle_deg", "direction_deg"}, {});
    const Node a = t["angle_deg"];
    const double angle = a.as_double();
    if (std::abs(angle) > 90.0) a.fail(fmt::format("must be within ±90, got {}", a.describe()));
    sc.plant_gravity = tilted_gravity(sc.params.gravity, kRadPerDeg * angle,
                                      kRadPerDeg * t["direction_deg"].as_double());
  }
}

/// The SI value of a joint coordinate written in the scenario's units: degrees for a revolute
/// joint, metres for a spatial arm's prismatic one (the `_deg` keys name the revolute unit).
double joint_unit(const description::RobotSpec& robot, int i) {
  return robot.spatial && robot.joints[i].spatial.type == description::JointType::prismatic
             ? 1.0
             : kRadPerDeg;
}

Eigen::VectorXd in_joint_units(const description::RobotSpec& robot, Eigen::VectorXd v) {
  for (int i = 0; i < v.size(); ++i) v[i] *= joint_unit(robot, i);
  return v;
}

/// A seed: a whole number in [0, 2^53] (every one exact as a double).
std::uint64_t read_seed(const Node& s) {
  const double v = s.as_non_negative(9007199254740992.0);
  if (v != std::floor(v)) s.fail(fmt::format("expected a whole number, got {}", s.describe()));
  return static_cast<std::uint64_t>(v);
}

/// perturbation: {seed, pulses, min_gap_s, from_s, to_s, width_min_s, width_max_s,
/// amplitude_min, amplitude_max}: per joint `pulses` Gaussian torque pulses, their centres
/// uniform in [from_s, to_s] and at least min_gap_s apart, widths and |amplitudes| uniform in
/// their ranges, signs even; drawn once here, so a seed is one profile.
void read_perturbation(const Node& root, Scenario& sc) {
  if (!root.has("perturbation")) return;
  const Node p = root["perturbation"];
  p.expect_map({"seed"}, {"pulses", "min_gap_s", "from_s", "to_s", "width_min_s", "width_max_s",
                          "amplitude_min", "amplitude_max"});
  const std::uint64_t seed = read_seed(p["seed"]);
  const int pulses = p.has("pulses") ? integer_in(p["pulses"], 0, 1000) : 3;
  const double gap = p.has("min_gap_s") ? p["min_gap_s"].as_non_negative(1e6) : 1.0;
  const double from = p.has("from_s") ? p["from_s"].as_non_negative(1e9) : 0.0;
  const double to = p.has("to_s") ? p["to_s"].as_non_negative(1e9) : 0.8 * sc.duration;
  auto pair = [&](const char* lo_key, double lo, const char* hi_key, double hi, bool pos) {
    if (p.has(lo_key))
      lo = pos ? positive(p[lo_key]) : p[lo_key].as_non_negative(description::kMaxTorque);
    if (p.has(hi_key))
      hi = pos ? positive(p[hi_key]) : p[hi_key].as_non_negative(description::kMaxTorque);
    if (hi < lo)
      (p.has(hi_key) ? p[hi_key] : p[lo_key])
          .fail(fmt::format("{} must be at least {} ({}), got {}", hi_key, lo_key, lo, hi));
    return std::pair<double, double>{lo, hi};
  };
  const auto [w0, w1] = pair("width_min_s", 0.05, "width_max_s", 0.1, true);
  const auto [a0, a1] = pair("amplitude_min", 0.1, "amplitude_max", 1.0, false);
  if (to < from)
    (p.has("to_s") ? p["to_s"] : p["from_s"])
        .fail(fmt::format("to_s must be at least from_s ({}), got {}", from, to));
  if (pulses > 1 && gap * (pulses - 1) > to - from)
    p.fail_at_key(fmt::format("{} pulses at least {} s apart do not fit in [{}, {}] s", pulses, gap,
                              from, to));
  std::mt19937_64 g(splitmix64(seed));
  const int n = sc.robot.dof();
  for (int j = 0; j < n; ++j) {
    // The centres: sorted uniform draws pushed apart by the gap (the gaps' slack drawn uniformly,
    // so every draw succeeds): c_k = from + u_(k) (to - from - gap (pulses - 1)) + k gap.
    std::vector<double> u(pulses);
    for (double& x : u) x = unit_uniform(g);
    std::sort(u.begin(), u.end());
    const double slack = to - from - gap * (pulses - 1);
    for (int k = 0; k < pulses; ++k) {
      TorquePulse tp;
      tp.joint = j;
      tp.time = from + u[k] * slack + k * gap;
      tp.width = w0 + (w1 - w0) * unit_uniform(g);
      const double a = a0 + (a1 - a0) * unit_uniform(g);
      tp.amplitude = unit_uniform(g) < 0.5 ? -a : a;
      sc.disturbance.pulses.push_back(tp);
    }
  }
}

/// measurement: {counts_per_rev, position_noise_deg, velocity_noise_deg_s, delay_s, seed}.
void read_measurement(const Node& root, Scenario& sc) {
  const int n = sc.robot.dof();
  sc.measurement = MeasurementConfig::none(n);
  if (!root.has("measurement")) return;
  const Node m = root["measurement"];
  m.expect_map({},
               {"counts_per_rev", "position_noise_deg", "velocity_noise_deg_s", "delay_s", "seed"});
  MeasurementConfig& c = sc.measurement;
  for (int i = 0; i < n; ++i) {
    const double unit = joint_unit(sc.robot, i);
    // Encoders count revolutions: a prismatic joint's position is not quantised.
    if (m.has("counts_per_rev") && unit != 1.0)
      c.count_step[i] = 2.0 * kPi / integer_in(m["counts_per_rev"], 1, 1'000'000'000);
    if (m.has("position_noise_deg"))
      c.position_sigma[i] = unit * m["position_noise_deg"].as_non_negative(kMaxSpeedDegS);
    if (m.has("velocity_noise_deg_s"))
      c.velocity_sigma[i] = unit * m["velocity_noise_deg_s"].as_non_negative(kMaxSpeedDegS);
  }
  if (m.has("delay_s")) {  // rounded to the nearest whole number of control periods
    const Node d = m["delay_s"];
    const double periods = std::round(d.as_non_negative(1e9) / sc.period);
    if (periods > kMaxDelayPeriods)
      d.fail(fmt::format("must be at most {:g} control periods, got {}", kMaxDelayPeriods,
                         d.describe()));
    c.delay_periods = static_cast<int>(periods);
  }
  if (m.has("seed")) c.seed = read_seed(m["seed"]);
}

/// actuation: {torque_noise, response_k, seed}.
void read_actuation(const Node& root, Scenario& sc) {
  if (!root.has("actuation")) return;
  const Node a = root["actuation"];
  a.expect_map({}, {"torque_noise", "response_k", "seed"});
  if (a.has("torque_noise"))
    sc.actuation.torque_noise = a["torque_noise"].as_non_negative(description::kMaxTorque);
  if (a.has("response_k")) {
    const Node k = a["response_k"];
    sc.actuation.response_k = k.as_positive();
    if (sc.actuation.response_k > 2.0)  // |1 - k| > 1: the response itself diverges
      k.fail(
          fmt::format("must be in (0, 2] (above 2 the response diverges), got {}", k.describe()));
  }
  if (a.has("seed")) sc.actuation.seed = read_seed(a["seed"]);
}

/// model_errors: {JOINT: {mass, inertia, com, viscous, coulomb}, ...}: per link the factors on
/// its mass, inertia and centre of mass (the side delta_on names) and offsets added to the
/// plant's friction of its joint (clamped at zero).
void read_model_errors(const Node& root, Scenario& sc) {
  const int n = sc.robot.dof();
  ModelErrors& e = sc.model_errors;
  e.mass = e.inertia = e.com = Eigen::VectorXd::Ones(n);
  if (!root.has("model_errors")) return;
  const Node m = root["model_errors"];
  std::vector<std::string> names;
  for (const auto& j : sc.robot.joints) names.push_back(j.name);
  std::vector<std::string_view> keys(names.begin(), names.end());
  m.expect_map({}, keys);
  auto factor = [](const Node& v) { return v.as_positive(kMaxDelta); };
  for (int i = 0; i < n; ++i) {
    if (!m.has(names[i])) continue;
    const Node l = m[names[i]];
    l.expect_map({}, {"mass", "inertia", "com", "viscous", "coulomb"});
    if (l.has("mass")) e.mass[i] = factor(l["mass"]);
    if (l.has("inertia")) e.inertia[i] = factor(l["inertia"]);
    if (l.has("com")) e.com[i] = factor(l["com"]);
    JointFriction& f = sc.friction.joints[i];
    if (l.has("viscous"))
      f.viscous = std::max(0.0, f.viscous + l["viscous"].as_bounded(description::kMaxFriction));
    if (l.has("coulomb"))
      f.coulomb = std::max(0.0, f.coulomb + l["coulomb"].as_bounded(description::kMaxFriction));
  }
}

/// joint_limits: stop | ignore.
void read_joint_limits(const Node& root, Scenario& sc) {
  if (!root.has("joint_limits")) return;
  const Node k = root["joint_limits"];
  const std::string v = k.as_string();
  if (v == "stop")
    sc.stop_at_joint_limits = true;
  else if (v == "ignore")
    sc.stop_at_joint_limits = false;
  else
    k.fail(fmt::format("expected 'stop' or 'ignore', got {}", k.describe()));
}

/// tolerance: {angle_deg, task_m}.
void read_tolerance(const Node& root, Scenario& sc) {
  if (!root.has("tolerance")) return;
  const Node t = root["tolerance"];
  t.expect_map({}, {"angle_deg", "task_m"});
  if (t.has("angle_deg")) sc.angle_tolerance = kRadPerDeg * positive(t["angle_deg"]);
  if (t.has("task_m")) sc.task_tolerance = positive(t["task_m"]);
}

/// wrap_after_brake: false | true | once (control::ErrorWrap).
control::ErrorWrap read_error_wrap(const Node& n) {
  const bool scalar = n.is_scalar();
  if (scalar && n.as_string() == "once") return control::ErrorWrap::once;
  if (scalar && n.as_string() == "true") return control::ErrorWrap::every_step;
  if (!scalar || n.as_string() != "false")
    n.fail(fmt::format("expected true, false or once, got {}", n.describe()));
  return control::ErrorWrap::none;
}

ControllerType read_controller_type(const Node& c, const Scenario& sc) {
  if (!c.is_map()) c.fail(fmt::format("expected a map, got {}", c.describe()));
  if (!c.has("type")) c.fail("missing key 'type'");
  const Node type = c["type"];
  const std::string ts = type.as_string();
  ControllerType t;
  if (ts == "joint_vsc")
    t = ControllerType::joint_vsc;
  else if (ts == "joint_pid")
    t = ControllerType::joint_pid;
  else if (ts == "cartesian_vsc")
    t = ControllerType::cartesian_vsc;
  else if (ts == "cartesian_pid")
    t = ControllerType::cartesian_pid;
  else if (ts == "lqr")
    t = ControllerType::lqr;
  else if (ts == "trajectory")
    t = ControllerType::trajectory;
  else
    type.fail(
        fmt::format("unknown controller '{}' (one of: joint_vsc, joint_pid, cartesian_vsc, "
                    "cartesian_pid, lqr, trajectory)",
                    ts));
  if (is_cartesian(t) && !sc.robot.has_cartesian())
    type.fail(sc.robot.spatial
                  ? fmt::format("robot '{}' has no Cartesian law (a spatial arm's x_a is r <= 3 "
                                "of x, y, z; it has r = {})",
                                sc.robot.name, sc.robot.actuated_count())
                  : fmt::format("robot '{}' has no Cartesian law (n = {} > 3)", sc.robot.name,
                                sc.robot.dof()));
  return t;
}

/// controller: {type: cartesian_*, reference, gains, ...}.
void read_cartesian_controller(const Node& c, Scenario& sc) {
  const int r = sc.robot.actuated_count();
  control::ControllerSpec& cs = sc.controller;
  c.expect_map({"type", "reference", "gains"},
               cs.pid_law()
                   ? std::initializer_list<std::string_view>{"gain_scale", "match_peak_torque"}
                   : std::initializer_list<std::string_view>{});
  const Node refs = c["reference"];
  refs.expect_sequence(r);
  for (int k = 0; k < r; ++k) {  // positions in metres; angles (phi, roll, pitch, yaw) in degrees
    const int c = sc.robot.cartesian[k];
    const bool angle = sc.robot.spatial ? c >= 3 : c == description::kTaskPhi;
    cs.references.push_back(read_reference(refs.at(k), angle ? kRadPerDeg : 1.0));
  }
  if (cs.pid_law())
    cs.pid = read_pid_gains(c["gains"], r);
  else
    cs.vsc = read_vsc_gains(c["gains"], r);
}

/// controller: {type: joint_*, controlled, braked, setpoint_deg | reference, brake, ...}.
void read_joint_controller(const Node& c, Scenario& sc) {
  const int n = sc.robot.dof(), r = sc.robot.actuated_count();
  control::ControllerSpec& cs = sc.controller;
  c.expect_map({"type", "controlled", "braked"},
               cs.pid_law()
                   ? std::initializer_list<std::string_view>{"setpoint_deg", "reference", "brake",
                                                             "wrap_after_brake", "gain_scale",
                                                             "match_peak_torque"}
                   : std::initializer_list<std::string_view>{"setpoint_deg", "reference", "brake",
                                                             "wrap_after_brake"});
  if (c.has("setpoint_deg") == c.has("reference"))
    c.fail("give exactly one of 'setpoint_deg' and 'reference'");
  if (c.has("setpoint_deg")) {
    const Eigen::VectorXd setpoint = in_joint_units(sc.robot, read_vector(c["setpoint_deg"], n));
    for (int i = 0; i < n; ++i) cs.references.push_back(control::Reference::constant(setpoint[i]));
  } else {
    const Node refs = c["reference"];
    refs.expect_sequence(n);
    for (int i = 0; i < n; ++i)
      cs.references.push_back(read_reference(refs.at(i), joint_unit(sc.robot, i)));
  }
  if (cs.pid_law()) {
    cs.pid = read_pid_gains(c["controlled"], r);
    cs.pid_braked = read_pid_gains(c["braked"], r);
  } else {
    cs.vsc = read_vsc_gains(c["controlled"], r);
    cs.vsc_braked = read_vsc_gains(c["braked"], r);
  }
  if (c.has("wrap_after_brake")) cs.wrap_after_brake = read_error_wrap(c["wrap_after_brake"]);
  if (c.has("brake")) {
    const Node b = c["brake"];
    b.expect_map({}, {"position_rad", "velocity_rad_s"});
    if (b.has("position_rad")) cs.brake.position = positive(b["position_rad"]);
    if (b.has("velocity_rad_s")) cs.brake.velocity = positive(b["velocity_rad_s"]);
  }
}

/// controller: {type: lqr, setpoint_deg, weights: {q, qd, tau}}. The gain is designed here once
/// on the numeric model with the controller's parameters, so that a set-point that is no
/// equilibrium, or a linearisation the weights cannot stabilise, is an error at its key.
void read_lqr_controller(const Node& c, Scenario& sc) {
  const int n = sc.robot.dof(), r = sc.robot.actuated_count();
  control::ControllerSpec& cs = sc.controller;
  c.expect_map({"type", "setpoint_deg"}, {"weights"});
  const Eigen::VectorXd setpoint = in_joint_units(sc.robot, read_vector(c["setpoint_deg"], n));
  for (int i = 0; i < n; ++i) cs.references.push_back(control::Reference::constant(setpoint[i]));
  if (c.has("weights")) {
    const Node w = c["weights"];
    w.expect_map({}, {"q", "qd", "tau"});
    // Each one number for all, or one per joint: Q = diag(q, qd) >= 0, R = diag(tau) > 0.
    const auto weight = [](const Node& v) {
      const double x = v.as_double();
      if (!(x >= 0 && x <= kMaxGain))
        v.fail(fmt::format("expected a weight in [0, {:g}], got {}", kMaxGain, v.describe()));
      return x;
    };
    const auto torque_weight = [](const Node& v) { return v.as_positive(kMaxGain); };
    if (w.has("q")) cs.lqr.q = read_scalar_or_vector(w["q"], n, weight);
    if (w.has("qd")) cs.lqr.qd = read_scalar_or_vector(w["qd"], n, weight);
    if (w.has("tau")) cs.lqr.tau = read_scalar_or_vector(w["tau"], r, torque_weight);
  }
  cs.period = sc.period;
  try {
    control::make_lqr_controller(cs, model::make_numeric_model(sc.robot, controller_params(sc)));
  } catch (const std::exception& e) {
    c["setpoint_deg"].fail(e.what());
  }
}

/// controller: {type: trajectory, reference: [r], gains: {kp, kd, ki}}: the actuated joints'
/// references, every passive joint free (control/trajectory_controller.h).
void read_trajectory_controller(const Node& c, Scenario& sc) {
  const int r = sc.robot.actuated_count();
  control::ControllerSpec& cs = sc.controller;
  c.expect_map({"type", "reference", "gains"}, {});
  const Node refs = c["reference"];
  refs.expect_sequence(r);
  const std::vector<int> act = sc.robot.actuated_joints();
  for (int k = 0; k < r; ++k)
    cs.references.push_back(read_reference(refs.at(k), joint_unit(sc.robot, act[k])));
  cs.pid = read_pid_gains(c["gains"], r);
}

/// A PID's gain_scale and match_peak_torque.
void read_pid_tuning(const Node& c, Scenario& sc, bool allow_match) {
  control::ControllerSpec& cs = sc.controller;
  if (!cs.pid_law()) return;
  if (c.has("gain_scale")) cs.gain_scale = positive(c["gain_scale"]);
  if (!c.has("match_peak_torque")) return;
  const Node m = c["match_peak_torque"];
  if (!allow_match)
    m.fail_at_key("a scenario named by match_peak_torque cannot itself match another");
  sc.match_peak_torque = load_matched(m);
  const Scenario& other = *sc.match_peak_torque;
  const int r = sc.robot.actuated_count();
  if (other.controller.pid_law() || other.controller.cartesian() != cs.cartesian())
    m.fail(fmt::format("must name a {} VSC scenario, '{}' is {}",
                       cs.cartesian() ? "Cartesian" : "joint-space", m.as_string(),
                       controller_name(other.controller.type)));
  if (other.robot.actuated_count() != r)
    m.fail(fmt::format("names a scenario for a robot with r = {}, this one has r = {}",
                       other.robot.actuated_count(), r));
}

/// model: another spec for the controller's model, of the robot's structure (its joints, which
/// of them are actuated, its axis signs, a spatial arm's geometry).
void read_model(const Node& root, Scenario& sc) {
  if (!root.has("model")) return;
  const Node node = root["model"];
  const description::RobotSpec m = load_robot(node);
  const int n = sc.robot.dof();
  if (m.dof() != n || m.spatial != sc.robot.spatial)
    node.fail(fmt::format("names a {} arm of n = {}; the robot is a {} arm of n = {}",
                          m.spatial ? "spatial" : "planar", m.dof(),
                          sc.robot.spatial ? "spatial" : "planar", n));
  for (int i = 0; i < n; ++i)
    if (m.joints[i].name != sc.robot.joints[i].name ||
        m.joints[i].actuated != sc.robot.joints[i].actuated)
      node.fail(fmt::format("joint {} is '{}' ({}), the robot's '{}' ({})", i + 1, m.joints[i].name,
                            m.joints[i].actuated ? "actuated" : "passive", sc.robot.joints[i].name,
                            sc.robot.joints[i].actuated ? "actuated" : "passive"));
  model::Params p = model::Params::from_spec(m);
  if (p.axis != sc.params.axis)
    node.fail("its axis signs are not the robot's (they are its structure)");
  if (p.spatial() && !(*p.geometry == *sc.params.geometry))
    node.fail("its joints' origins, axes or tip frame are not the robot's (its structure)");
  p.gravity = sc.params.gravity;
  p.gravity3 = sc.params.gravity3;
  sc.model = std::move(p);
}

/// delta, delta_on: the uncertainty and the side of the loop it scales.
void read_uncertainty(const Node& root, Scenario& sc) {
  if (root.has("delta")) sc.delta = root["delta"].as_positive(kMaxDelta);
  if (!root.has("delta_on")) return;
  const Node side = root["delta_on"];
  const std::string v = side.as_string();
  if (v == "plant")
    sc.delta_on = DeltaSide::plant;
  else if (v == "controller")
    sc.delta_on = DeltaSide::controller;
  else
    side.fail(fmt::format("expected 'plant' or 'controller', got {}", side.describe()));
}

Scenario read_scenario(const Node& root, bool allow_match) {
  root.expect_map({"robot", "duration_s", "initial_deg", "controller"},
                  {"name", "gravity", "model", "delta", "delta_on", "control_period_s", "substeps",
                   "log_every", "initial_velocity_deg_s", "friction", "friction_smoothing_rad_s",
                   "torque_limit", "disturbance", "tolerance", "joint_limits", "measurement",
                   "actuation", "perturbation", "model_errors"});
  Scenario sc;
  sc.file = root.file();
  sc.name = root.has("name") ? root["name"].as_folder_name()  // runs/NAME by default
                             : std::filesystem::path(sc.file).stem().string();
  sc.robot = load_robot(root["robot"]);
  const int n = sc.robot.dof();
  sc.params = model::Params::from_spec(sc.robot);
  if (root.has("gravity")) {  // the plane's 2-vector, a spatial arm's 3-vector (base frame)
    if (sc.robot.spatial)
      sc.params.gravity3 = read_vector(root["gravity"], 3, 1.0, gravity_value);
    else
      sc.params.gravity = read_vector(root["gravity"], 2, 1.0, gravity_value);
  }
  sc.plant_gravity = sc.params.gravity;
  read_model(root, sc);
  read_uncertainty(root, sc);
  read_timing(root, sc);
  sc.q0 = in_joint_units(sc.robot, read_vector(root["initial_deg"], n));
  sc.qd0 = root.has("initial_velocity_deg_s")
               ? in_joint_units(sc.robot,
                                read_vector(root["initial_velocity_deg_s"], n, 1.0, speed_deg_s))
               : Eigen::VectorXd::Zero(n);
  read_friction(root, sc);
  read_torque_limit(root, sc);
  read_disturbance(root, sc);
  read_perturbation(root, sc);
  read_measurement(root, sc);
  read_actuation(root, sc);
  read_model_errors(root, sc);
  read_tolerance(root, sc);
  read_joint_limits(root, sc);

  const Node c = root["controller"];
  sc.controller.type = read_controller_type(c, sc);
  if (sc.controller.cartesian())
    read_cartesian_controller(c, sc);
  else if (sc.controller.type == ControllerType::lqr)
    read_lqr_controller(c, sc);
  else if (sc.controller.type == ControllerType::trajectory)
    read_trajectory_controller(c, sc);
  else
    read_joint_controller(c, sc);
  read_pid_tuning(c, sc, allow_match);
  return sc;
}

}  // namespace

const char* delta_side_name(DeltaSide side) {
  return side == DeltaSide::plant ? "plant" : "controller";
}

bool ModelErrors::none() const {
  return (mass.array() == 1.0).all() && (inertia.array() == 1.0).all() &&
         (com.array() == 1.0).all();
}

namespace {

/// The parameters of the side `side`: the robot's (the controller's own `model` where the
/// scenario names one), with delta (§5) and the per-link model errors where delta_on names it.
model::Params side_params(const Scenario& sc, DeltaSide side) {
  const model::Params& base = side == DeltaSide::controller && sc.model ? *sc.model : sc.params;
  if (sc.delta_on != side) return base;
  model::Params p = base.scaled(sc.delta);
  const ModelErrors& e = sc.model_errors;
  if (e.mass.size() == 0 || e.none()) return p;
  p.mass.array() *= e.mass.array();
  if (p.spatial()) {
    for (int i = 0; i < p.dof(); ++i) {
      p.inertia3.col(i) *= e.inertia[i];
      p.com3.col(i) *= e.com[i];
    }
  } else {
    p.inertia.array() *= e.inertia.array();
    p.com.array() *= e.com.array();
    p.com_across.array() *= e.com.array();
  }
  return p;
}

}  // namespace

model::Params plant_params(const Scenario& sc) { return side_params(sc, DeltaSide::plant); }

model::Params controller_params(const Scenario& sc) {
  return side_params(sc, DeltaSide::controller);
}

Scenario parse_scenario(const std::string& yaml, const std::string& file) {
  return read_scenario(description::parse_yaml(yaml, file), true);
}

Scenario read_scenario(const description::Node& root) { return read_scenario(root, true); }

Scenario load_scenario(const std::string& path) {
  return read_scenario(description::load_yaml_file(path), true);
}

}  // namespace underact::sim
