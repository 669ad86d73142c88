#include "runtime/cli/check_command.h"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "description/robot_description.h"
#include "runtime/cli/cli_error.h"
#include "runtime/model/numeric_model.h"
#include "runtime/report/markdown_table.h"
#include "runtime/sim/simulation.h"

namespace underact::cli {

namespace {

std::vector<std::string> joint_names(const description::RobotSpec& spec,
                                     const std::vector<int>& idx) {
  return model::choice_names(spec, idx);
}

std::vector<std::string> task_names(const description::RobotSpec& spec,
                                    const std::vector<int>& idx) {
  return model::choice_names(spec, idx, true);
}

io::Json stats_json(const coupling::CouplingStats& s) {
  return {{"min", io::number(s.min)},
          {"p5", io::number(s.p5)},
          {"median", io::number(s.median)},
          {"near_singular", io::number(s.near_singular)},
          {"weak", s.weak()}};
}

io::Json authority_json(const coupling::AuthorityStats& a) {
  return {{"authority_min", io::number(a.min)},
          {"authority_p5", io::number(a.p5)},
          {"authority_median", io::number(a.median)},
          {"authority_short", io::number(a.short_share)},
          {"authority_enough", a.enough()}};
}

/// A torque authority for the table: "inf" where unbounded.
std::string authority_cell(double a) {
  return std::isinf(a) ? std::string("inf") : fmt::format("{:.3g}", a);
}

/// The names of joint choice `k` of `rep`: q_c and q_d.
io::Json choice_json(const description::RobotSpec& spec, const model::CouplingChoice& c) {
  return {{"controlled", model::choice_names(spec, c.controlled)},
          {"driving", model::choice_names(spec, c.driving)}};
}

/// One row: the leading cells, then min, p5, median, the near-singular share, in joint space
/// the torque authority's p5 and its share below 1, and a note.
void add_row(report::MarkdownTable& t, std::vector<std::string> cells,
             const coupling::CouplingStats& s, bool spec_choice,
             const coupling::AuthorityStats* authority = nullptr) {
  cells.push_back(fmt::format("{:.3f}", s.min));
  cells.push_back(fmt::format("{:.3f}", s.p5));
  cells.push_back(fmt::format("{:.3f}", s.median));
  cells.push_back(fmt::format("{:.1f} %", 100.0 * s.near_singular));
  if (authority) {
    cells.push_back(authority_cell(authority->p5));
    cells.push_back(fmt::format("{:.1f} %", 100.0 * authority->short_share));
  }
  std::vector<std::string> note;
  if (authority && !authority->enough()) note.emplace_back("short of torque");
  if (s.weak()) note.emplace_back("weak");
  if (spec_choice) note.emplace_back("the spec's");
  cells.push_back(fmt::format("{}", fmt::join(note, ", ")));
  t.add_row(std::move(cells));
}

std::string joined(const std::vector<std::string>& v) {
  return fmt::format("{}", fmt::join(v, ", "));
}

/// Why `a` and `b` are not the same arm for `check --scenario` (a URDF and its overlay are):
/// "" where they are. Compares the joints, their actuation and torque limits, and M and the
/// gravity torques at a few seeded configurations.
std::string arm_difference(const description::RobotSpec& a, const description::RobotSpec& b) {
  if (a.dof() != b.dof() || a.spatial != b.spatial)
    return fmt::format("{} joints, the check's SPEC has {}", a.dof(), b.dof());
  for (int i = 0; i < a.dof(); ++i) {
    const description::JointSpec &x = a.joints[i], &y = b.joints[i];
    if (x.name != y.name)
      return fmt::format("joint {} is '{}', the SPEC's is '{}'", i + 1, x.name, y.name);
    if (x.actuated != y.actuated)
      return fmt::format("joint '{}' is {}, the SPEC's is {}", x.name,
                         x.actuated ? "actuated" : "passive", y.actuated ? "actuated" : "passive");
    if (x.torque_limit != y.torque_limit)
      return fmt::format("joint '{}' has another torque_limit than the SPEC's", x.name);
  }
  const int n = a.dof();
  const model::Params pa = model::Params::from_spec(a), pb = model::Params::from_spec(b);
  model::NumericData da(n), db(n);
  Eigen::MatrixXd Ma(n, n), Mb(n, n);
  Eigen::VectorXd ga(n), gb(n), q(n);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  coupling::ConfigurationSampler sampler(model::joint_ranges(a), coupling::kDefaultSeed);
  for (int k = 0; k < 8; ++k) {
    sampler.next(q);
    mass_matrix(pa, da, q, Ma);
    mass_matrix(pb, db, q, Mb);
    bias(pa, da, q, zero, ga);
    bias(pb, db, q, zero, gb);
    const double scale = 1.0 + Mb.norm() + gb.norm();
    if ((Ma - Mb).norm() + (ga - gb).norm() > 1e-9 * scale)
      return "its masses, lengths or gravity differ from the SPEC's (M or the gravity torques)";
  }
  return "";
}

/// The largest |q~| at the end of a run, in degrees (NaN where there is none).
double final_error(const sim::RunSummary& s) {
  double e = std::numeric_limits<double>::quiet_NaN();
  for (Eigen::Index i = 0; i < s.final_error_deg.size(); ++i)
    if (std::isfinite(s.final_error_deg[i]))
      e = std::isnan(e) ? std::abs(s.final_error_deg[i])
                        : std::max(e, std::abs(s.final_error_deg[i]));
  return e;
}

io::Json run_json(const description::RobotSpec& spec, const model::CouplingReport& rep,
                  const CandidateRun& run) {
  io::Json e = choice_json(spec, rep.joint[run.choice]);
  e["ok"] = run.ok;
  e["error"] = run.ok ? io::Json(nullptr) : io::Json(run.error);
  e["converged"] = run.ok && run.summary.converged;
  io::Json brakes = io::Json::array();
  for (double t : run.summary.brake_times_s) brakes.push_back(io::number(t));
  e["brake_times_s"] = brakes;
  e["final_error_deg"] = io::number(final_error(run.summary));
  e["diagnosis"] =
      run.summary.diagnosis.empty() ? io::Json(nullptr) : io::Json(run.summary.diagnosis);
  return e;
}

/// The q_c of the first converged run, or null.
const CandidateRun* first_converged(const std::vector<CandidateRun>& runs) {
  for (const CandidateRun& r : runs)
    if (r.ok && r.summary.converged) return &r;
  return nullptr;
}

}  // namespace

sim::Scenario load_check_scenario(const std::string& path, const description::RobotSpec& spec) {
  const description::Node root = description::load_yaml_file(path);
  sim::Scenario sc = sim::read_scenario(root);
  if (sc.controller.cartesian())
    root["controller"]["type"].fail(
        "check --scenario runs joint-space scenarios only: a Cartesian scenario's references "
        "are those of its own x_a, so another x_a would be another task");
  if (!sc.controller.braking())
    root["controller"]["type"].fail(
        "check --scenario compares choices of q_c, which an LQR does not use (it balances with "
        "every passive joint free)");
  if (const std::string why = arm_difference(sc.robot, spec); !why.empty())
    root["robot"].fail(
        fmt::format("must be the arm of the check's SPEC ('{}'): {}", spec.name, why));
  sc.backend =
      model::Backend::numeric;  // another q_c is other generated kernels; numeric needs none
  return sc;
}

std::vector<CandidateRun> run_candidates(const sim::Scenario& scenario,
                                         const model::CouplingReport& rep) {
  const auto count = static_cast<int>(rep.joint_rank.size());
  std::vector<CandidateRun> runs(static_cast<std::size_t>(count));
  tbb::parallel_for(0, count, [&](int k) {
    CandidateRun& run = runs[static_cast<std::size_t>(k)];
    run.choice = rep.joint_rank[static_cast<std::size_t>(k)];
    try {
      sim::Scenario sc = scenario;
      sc.robot.controlled = rep.joint[run.choice].controlled;  // q_c of eq. (5), this candidate
      run.summary = sim::run_scenario(sc)->summary();
      run.ok = true;
    } catch (const std::exception& e) {
      run.error = e.what();
    }
  });
  // Converged first; stable, so each group keeps the check's order.
  std::stable_partition(runs.begin(), runs.end(),
                        [](const CandidateRun& r) { return r.ok && r.summary.converged; });
  return runs;
}

io::Json check_json(const description::RobotSpec& spec, const model::CouplingReport& rep,
                    const CheckOptions& o, const std::vector<CandidateRun>& runs) {
  io::Json j;
  io::Json choices = io::Json::array();
  for (int k : rep.joint_rank) {
    const model::CouplingChoice& c = rep.joint[k];
    io::Json e = choice_json(spec, c);
    e.update(stats_json(c.stats));
    e.update(authority_json(c.authority));
    choices.push_back(e);
  }
  j["choices"] = choices;
  j["recommended"] = joint_names(spec, rep.joint[rep.joint_rank.front()].controlled);
  j["samples"] = o.samples;
  j["seed"] = o.seed;
  if (rep.cartesian.empty()) {
    j["cartesian"] = nullptr;
  } else {
    io::Json cart = io::Json::array();
    for (int k : rep.cartesian_rank) {
      io::Json e = {{"controlled", task_names(spec, rep.cartesian[k].controlled)}};
      e.update(stats_json(rep.cartesian[k].stats));
      cart.push_back(e);
    }
    j["cartesian"] = {
        {"choices", cart},
        {"recommended", task_names(spec, rep.cartesian[rep.cartesian_rank.front()].controlled)}};
  }
  if (o.scenario_path.empty()) {
    j["scenario"] = nullptr;
    return j;
  }
  io::Json list = io::Json::array();
  for (const CandidateRun& r : runs) list.push_back(run_json(spec, rep, r));
  const CandidateRun* best = first_converged(runs);
  j["scenario"] = {
      {"file", o.scenario_path},
      {"runs", list},
      {"recommended",
       best ? io::Json(joint_names(spec, rep.joint[best->choice].controlled)) : io::Json(nullptr)}};
  return j;
}

void run_check(const CheckOptions& o, std::ostream& out) {
  if (o.samples < 1 || o.samples > 10'000'000)
    throw UsageError(fmt::format("--samples: must be from 1 to 1e7, got {}", o.samples));
  const description::RobotSpec spec = description::load_robot_description(o.spec_path);
  // The scenario is checked before the sampling: a bad file is exit 2 at once.
  sim::Scenario scenario;
  if (!o.scenario_path.empty()) scenario = load_check_scenario(o.scenario_path, spec);
  const model::CouplingReport rep =
      model::check_coupling(spec, model::Params::from_spec(spec), {o.samples, o.seed});
  std::vector<CandidateRun> runs;
  if (!o.scenario_path.empty()) runs = run_candidates(scenario, rep);
  if (o.json) {
    out << io::dump(check_json(spec, rep, o, runs)) << '\n';
    return;
  }
  out << fmt::format(
      "{}: {} samples of the joint ranges (seed {}); coupling index c in [0, 1]; near singular: "
      "c < {}; weak: more than 5 % of the samples near singular; torque authority a: the "
      "driving joints' torque limits against gravity (a < 1: short of torque); ranked by the "
      "5th percentile of a (at least 1 first), then of c\n\n",
      o.spec_path, o.samples, o.seed, coupling::kNearSingular);
  out << "Joint space, eqs. (17) and (20): c = sigma_min(M_pp^-1/2 M_pd M_dd^-1/2); eqs. (1) and "
         "(5) with the actuated q_c at rest: a = sigma_min(G T) / |h|\n\n";
  report::MarkdownTable t(
      {"q_c", "q_d", "min", "p5", "median", "near singular", "authority p5", "a < 1", ""},
      "llrrrrrrl");
  for (int k : rep.joint_rank) {
    const model::CouplingChoice& c = rep.joint[k];
    add_row(t, {joined(joint_names(spec, c.controlled)), joined(joint_names(spec, c.driving))},
            c.stats, model::same_choice(c.controlled, spec.controlled), &c.authority);
  }
  out << t.render();
  out << fmt::format("\nrecommended: control: {{controlled: [{}]}}\n",
                     joined(joint_names(spec, rep.joint[rep.joint_rank.front()].controlled)));
  if (!o.scenario_path.empty()) {
    out << fmt::format(
        "\nScenario {} under every q_c (numeric backend): converged first, then the order "
        "above\n\n",
        o.scenario_path);
    report::MarkdownTable st({"q_c", "q_d", "converged", "brake s", "final |q~| deg", "diagnosis"},
                             "llrrrl");
    for (const CandidateRun& r : runs) {
      const model::CouplingChoice& c = rep.joint[r.choice];
      std::vector<std::string> brakes;
      for (double b : r.summary.brake_times_s)
        brakes.push_back(std::isnan(b) ? std::string("-") : fmt::format("{:.3f}", b));
      const double e = final_error(r.summary);
      st.add_row({joined(joint_names(spec, c.controlled)), joined(joint_names(spec, c.driving)),
                  r.ok ? (r.summary.converged ? "yes" : "no") : "failed",
                  r.ok ? joined(brakes) : "-",
                  r.ok && !std::isnan(e) ? fmt::format("{:.3g}", e) : "-",
                  r.ok ? r.summary.diagnosis : r.error});
    }
    out << st.render();
    const CandidateRun* best = first_converged(runs);
    out << (best ? fmt::format("\nrecommended by the runs: control: {{controlled: [{}]}}\n",
                               joined(joint_names(spec, rep.joint[best->choice].controlled)))
                 : fmt::format("\nno q_c converged on {}\n", o.scenario_path));
  }
  if (rep.cartesian.empty()) return;
  out << "\nCartesian space, eq. (12): c = sigma_min(M_pp^-1/2 M_p K_p (K_p^T M K_p)^-1/2)\n\n";
  report::MarkdownTable ct({"x_a", "min", "p5", "median", "near singular", ""}, "lrrrrl");
  for (int k : rep.cartesian_rank) {
    const model::CouplingChoice& c = rep.cartesian[k];
    add_row(ct, {joined(task_names(spec, c.controlled))}, c.stats,
            model::same_choice(c.controlled, spec.cartesian));
  }
  out << ct.render();
  out << fmt::format(
      "\nrecommended: control: {{cartesian: [{}]}}\n",
      joined(task_names(spec, rep.cartesian[rep.cartesian_rank.front()].controlled)));
}

}  // namespace underact::cli
