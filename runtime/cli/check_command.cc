#include "runtime/cli/check_command.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>

#include "description/robot_description.h"
#include "runtime/cli/cli_error.h"
#include "runtime/report/markdown_table.h"

namespace underact::cli {

namespace {

std::vector<std::string> joint_names(const description::RobotSpec& spec,
                                     const std::vector<int>& idx) {
  return choice_names(spec, idx);
}

std::vector<std::string> task_names(const description::RobotSpec& spec,
                                    const std::vector<int>& idx) {
  return choice_names(spec, idx, true);
}

io::Json stats_json(const coupling::CouplingStats& s) {
  return {{"min", io::number(s.min)},
          {"p5", io::number(s.p5)},
          {"median", io::number(s.median)},
          {"near_singular", io::number(s.near_singular)},
          {"weak", s.weak()}};
}

/// One row: the leading cells, then min, p5, median, the near-singular share and a note.
void add_row(report::MarkdownTable& t, std::vector<std::string> cells,
             const coupling::CouplingStats& s, bool spec_choice) {
  cells.push_back(fmt::format("{:.3f}", s.min));
  cells.push_back(fmt::format("{:.3f}", s.p5));
  cells.push_back(fmt::format("{:.3f}", s.median));
  cells.push_back(fmt::format("{:.1f} %", 100.0 * s.near_singular));
  std::vector<std::string> note;
  if (s.weak()) note.emplace_back("weak");
  if (spec_choice) note.emplace_back("the spec's");
  cells.push_back(fmt::format("{}", fmt::join(note, ", ")));
  t.add_row(std::move(cells));
}

std::string joined(const std::vector<std::string>& v) {
  return fmt::format("{}", fmt::join(v, ", "));
}

}  // namespace

io::Json check_json(const description::RobotSpec& spec, const CouplingReport& rep,
                    const CheckOptions& o) {
  io::Json j;
  io::Json choices = io::Json::array();
  for (int k : rep.joint_rank) {
    const CouplingChoice& c = rep.joint[k];
    io::Json e = {{"controlled", joint_names(spec, c.controlled)},
                  {"driving", joint_names(spec, c.driving)}};
    e.update(stats_json(c.stats));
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
  return j;
}

void run_check(const CheckOptions& o, std::ostream& out) {
  if (o.samples < 1 || o.samples > 10'000'000)
    throw UsageError(fmt::format("--samples: must be from 1 to 1e7, got {}", o.samples));
  const description::RobotSpec spec = description::load_robot_description(o.spec_path);
  const CouplingReport rep = check_coupling(spec, Params::from_spec(spec), {o.samples, o.seed});
  if (o.json) {
    out << io::dump(check_json(spec, rep, o)) << '\n';
    return;
  }
  out << fmt::format(
      "{}: {} samples of the joint ranges (seed {}); coupling index c in [0, 1]; near singular: "
      "c < {}; weak: more than 5 % of the samples near singular; ranked by the 5th "
      "percentile\n\n",
      o.spec_path, o.samples, o.seed, coupling::kNearSingular);
  out << "Joint space, eqs. (17) and (20): c = sigma_min(M_pp^-1/2 M_pd M_dd^-1/2)\n\n";
  report::MarkdownTable t({"q_c", "q_d", "min", "p5", "median", "near singular", ""}, "llrrrrl");
  for (int k : rep.joint_rank) {
    const CouplingChoice& c = rep.joint[k];
    add_row(t, {joined(joint_names(spec, c.controlled)), joined(joint_names(spec, c.driving))},
            c.stats, same_choice(c.controlled, spec.controlled));
  }
  out << t.render();
  out << fmt::format("\nrecommended: control: {{controlled: [{}]}}\n",
                     joined(joint_names(spec, rep.joint[rep.joint_rank.front()].controlled)));
  if (rep.cartesian.empty()) return;
  out << "\nCartesian space, eq. (12): c = sigma_min(M_pp^-1/2 M_p K_p (K_p^T M K_p)^-1/2)\n\n";
  report::MarkdownTable ct({"x_a", "min", "p5", "median", "near singular", ""}, "lrrrrl");
  for (int k : rep.cartesian_rank) {
    const CouplingChoice& c = rep.cartesian[k];
    add_row(ct, {joined(task_names(spec, c.controlled))}, c.stats,
            same_choice(c.controlled, spec.cartesian));
  }
  out << ct.render();
  out << fmt::format(
      "\nrecommended: control: {{cartesian: [{}]}}\n",
      joined(task_names(spec, rep.cartesian[rep.cartesian_rank.front()].controlled)));
}

}  // namespace underact::cli
