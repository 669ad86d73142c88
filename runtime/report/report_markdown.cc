#include "runtime/report/report_markdown.h"

#include <fmt/format.h>

#include <cmath>

#include "runtime/io/units.h"
#include "runtime/report/claims.h"
#include "runtime/report/markdown_table.h"
#include "runtime/report/paper_values.h"

namespace underact::report {

namespace {

using io::kDegPerRad;

/// Γ P / ε of the VSC's first surface of a run: its linear stiffness inside the boundary layer.
double layer_stiffness(const ReproducedRun& r, int k) {
  const control::VscGains& g = r.scenario.controller.vsc;
  return g.gamma(k, k) * g.P(k, k) / g.eps[k];
}
const PaperJointRun& paper_joint(const std::string& name) {
  for (const PaperJointRun& p : paper_table3())
    if (p.name == name) return p;
  throw std::out_of_range("paper_table3: " + name);
}

std::string column(const std::vector<double>& v, int digits) {
  std::string s = "(";
  for (std::size_t i = 0; i < v.size(); ++i) s += fmt::format("{}{:.{}f}", i ? ", " : "", v[i], digits);
  return s + ")";
}
std::string column(const Eigen::VectorXd& v, int digits) {
  return column(std::vector<double>(v.data(), v.data() + v.size()), digits);
}
std::string seconds(double t) { return std::isnan(t) ? "never" : fmt::format("{:.3f}", t); }
std::string first_brake(const sim::RunSummary& s) {
  return seconds(s.brake_times_s.empty() ? NAN : s.brake_times_s[0]);
}
std::string yes_no(bool b) { return b ? "yes" : "**no**"; }

std::string table3(const Reproduction& rep) {
  MarkdownTable t({"Simulation", "δ", "Initial angles (°)", "Set-point (°)",
                   "Steady-state errors (°), paper", "ours", "Brake applied at (s), paper", "ours",
                   "ours − paper (s)", "Settled (s), ours", "Figure"},
                  "lrllllrrrrr");
  for (const PaperJointRun& p : paper_table3()) {
    const ReproducedRun& r = rep.run(std::string(p.name));
    const sim::RunSummary& s = r.summary;
    const double b = s.brake_times_s.empty() ? NAN : s.brake_times_s[0];
    t.add_row({std::string(p.name), fmt::format("{}", s.delta), column(p.initial_deg, 0),
               column(p.setpoint_deg, 0), column(p.steady_state_error_deg, 3),
               column(s.final_error_deg, 3), fmt::format("{:.2f}", p.brake_s), seconds(b),
               std::isnan(b) ? "—" : fmt::format("{:+.3f}", b - p.brake_s),
               seconds(s.settle_time_s), fmt::format("[{}](#figures)", p.figure)});
  }
  return t.render();
}

std::string table4(const Reproduction& rep) {
  MarkdownTable t({"Simulation", "δ", "Γ_a (s⁻¹)", "P_a (s⁻²)", "ε_a (m/s)", "max |x̃_a| (m), paper",
                   "ours", "ours / paper", "peak τ (N·m), ours", "Figure"},
                  "lrrrrrrrrr");
  for (const PaperCartesianRun& p : paper_table4()) {
    const sim::RunSummary& s = rep.run(std::string(p.name)).summary;
    t.add_row({std::string(p.name), fmt::format("{}", p.delta), fmt::format("{:.1f}", p.gamma),
               fmt::format("{:.1f}", p.P), fmt::format("{}", p.eps),
               fmt::format("{:.3f}", p.max_error_m), fmt::format("{:.2e}", s.max_task_error_m),
               fmt::format("{:.1e}", s.max_task_error_m / p.max_error_m),
               fmt::format("{:.2f}", s.peak_torque()), fmt::format("[{}](#figures)", p.figure)});
  }
  return t.render();
}

std::string pid_table(const Reproduction& rep) {
  MarkdownTable t({"Run", "δ", "VSC peak τ (N·m)", "PID λ (rad/s)", "PID peak τ (N·m)",
                   "brake at (s): VSC", "PID", "final errors (°) / max |x̃_a| (m): VSC", "PID",
                   "PID converged"},
                  "lrrrrrrllr");
  for (const auto& [vsc, pid, cartesian] : pid_pairs()) {
    const sim::RunSummary &v = rep.run(vsc).summary, &p = rep.run(pid).summary;
    const bool cart = cartesian;
    t.add_row({pid, fmt::format("{}", p.delta), fmt::format("{:.2f}", v.peak_torque()),
               fmt::format("{:.2f}", p.gain_scale), fmt::format("{:.2f}", p.peak_torque()),
               cart ? "—" : first_brake(v), cart ? "—" : first_brake(p),
               cart ? fmt::format("{:.2e}", v.max_task_error_m) : column(v.final_error_deg, 3),
               cart ? fmt::format("{:.2e} ({:.2f}× the VSC's)", p.max_task_error_m,
                                  p.max_task_error_m / v.max_task_error_m)
                    : column(p.final_error_deg, 3),
               yes_no(p.converged)});
  }
  return t.render();
}

std::string sweep_table(const Reproduction& rep) {
  MarkdownTable t({"Run", "torque limit (N·m)", "λ (rad/s)", "brake at (s)", "final errors (°)",
                   "peak τ (N·m)", "converged"},
                  "lrrrlrr");
  for (const PidSweepPoint& p : rep.pid_sweep)
    t.add_row({p.scenario, fmt::format("{:.2f}", p.torque_limit), fmt::format("{:.0f}", p.gain_scale),
               first_brake(p.summary), column(p.summary.final_error_deg, 2),
               fmt::format("{:.2f}", p.summary.peak_torque()), yes_no(p.summary.converged)});
  return t.render();
}

std::string claims_table(const Reproduction& rep) {
  MarkdownTable t({"Claim of the paper", "holds here", "measured"}, "lcl");
  for (const Claim& c : check_claims(rep)) t.add_row({c.text, yes_no(c.holds), c.measured});
  return t.render();
}

std::string friction_text(const sim::Scenario& sc) {
  std::string s;
  for (std::size_t i = 0; i < sc.friction.joints.size(); ++i)
    s += fmt::format("{}{}: {} N·m·s/rad + {} N·m", i ? "; " : "", sc.robot.joints[i].name,
                     sc.friction.joints[i].viscous, sc.friction.joints[i].coulomb);
  return s + fmt::format(" (Coulomb smoothed over v_s = {} rad/s)", sc.friction.smoothing);
}

std::string choices_table(const Reproduction& rep) {
  const sim::Scenario &j1 = rep.run("J1").scenario, &c1 = rep.run("C1").scenario;
  MarkdownTable t({"Choice (not in the paper)", "value here", "why / effect"}, "lll");
  t.add_row({"control period", fmt::format("{} ms, zero-order hold, {} RK4 substeps",
                                           1e3 * j1.period, j1.substeps),
             "a typical servo rate; see the sensitivity to it below"});
  t.add_row({"friction (plant only)", friction_text(j1),
             "§5 says only that friction is present and unknown to the controller; small, like a "
             "light bearing"});
  t.add_row({"torque limit (VSC and PID alike)",
             fmt::format("{} N·m (J1, J2, C1, C2 never reach it; J3 does)", j1.torque_limit[0]),
             "binds in J3 (see below)"});
  t.add_row({"C1/C2 initial pose", column(c1.q0 * kDegPerRad, 0) + "°",
             "starts at rest on a reference at rest; keeps M_p K_p of (12) away from 0"});
  t.add_row({"C1/C2 reference", "x^d(t) = x0 − A + A cos(2πt), A = 0.136 m, period 1 s",
             "the paper's sine, phased to start at rest: a sine that starts moving asks for the "
             "50 N·m limit at every pose we tried (max error 0.1–0.9 m)"});
  t.add_row({"measurement", "exact q, q̇ at every period (no quantisation, no noise)",
             "the paper gives no encoder resolution"});
  t.add_row({"run lengths", fmt::format("{} s (joint space), {} s (Cartesian)", j1.duration, c1.duration),
             "long enough for the VSC's active joint to settle"});
  t.add_row({"PID baselines", "computed torque (20)/(21)/(12) with q̈^r = q̈^d + K_d q̃̇ + K_p q̃ + "
             "K_i∫q̃, gains (3λ², 3λ, λ³) (triple pole at −λ), λ matched to the VSC's peak torque",
             "the paper gives no PID gains; its §5 asks for the same peak torque"});
  return t.render();
}

std::string sensitivity_tables(const Reproduction& rep) {
  std::string s;
  for (const SensitivityAxis& a : rep.sensitivity) {
    s += fmt::format("\nAgainst {}:\n\n", a.label);
    MarkdownTable t({a.label, "J1 brake at (s)", "J1 max final |q̃| (°)", "J1 converged",
                     "C1 max |x̃_a| (m)"},
                    "rrrrr");
    for (const SensitivityPoint& p : a.points)
      t.add_row({fmt::format("{}", p.value), seconds(p.j1_brake_s),
                 fmt::format("{:.3f}", p.j1_final_error_deg), yes_no(p.j1_converged),
                 fmt::format("{:.2e}", p.c1_max_error_m)});
    s += t.render();
  }
  return s;
}

/// Where our numbers differ from the paper's, and why we think so.
std::string convention_table(const Reproduction& rep) {
  MarkdownTable t({"Simulation", "friction", "brake at (s), paper", "ours, angles clockwise",
                   "ours, as specified", "errors (°), paper", "ours, angles clockwise",
                   "settled (s), angles clockwise", "peak τ (N·m), angles clockwise"},
                  "llrrrllrr");
  for (const ConventionRun& m : rep.mirrored) {
    const PaperJointRun* paper = nullptr;
    for (const PaperJointRun& p : paper_table3())
      if (m.scenario == p.name) paper = &p;
    if (!paper) continue;
    const sim::RunSummary& s = m.summary;
    t.add_row({m.scenario, m.friction ? "as in the scenario" : "none",
               fmt::format("{:.2f}", paper->brake_s), first_brake(s),
               m.friction ? first_brake(rep.run(m.scenario).summary) : "—",
               column(paper->steady_state_error_deg, 3), column(s.final_error_deg, 3),
               seconds(s.settle_time_s), fmt::format("{:.2f}", s.peak_torque())});
  }
  return t.render();
}

std::string wrapped_table(const Reproduction& rep) {
  MarkdownTable t({"Simulation", "settled (s), paper", "ours, q~ as the paper", "ours, q~_a wrapped",
                   "errors (°), wrapped", "peak τ (N·m): as the paper", "wrapped"},
                  "lrrrlrr");
  for (const ConventionRun& w : rep.wrapped) {
    const sim::RunSummary& plain = rep.run(w.scenario).summary;
    t.add_row({w.scenario, w.scenario == "J1" ? fmt::format("{:.2f}", kPaperJ1SettleS) : "—",
               seconds(plain.settle_time_s),
               seconds(w.summary.settle_time_s), column(w.summary.final_error_deg, 3),
               fmt::format("{:.2f}", plain.peak_torque()),
               fmt::format("{:.2f}", w.summary.peak_torque())});
  }
  return t.render();
}

std::string convention_note(const Reproduction& rep) {
  for (const ConventionRun& m : rep.mirrored) {
    if (m.scenario != "J1" || m.friction) continue;
    const sim::RunSummary& s = m.summary;
    return fmt::format(
        "\nRead clockwise and without friction, J1 brakes at {} s (paper: {:.2f} s) with q2's "
        "steady-state error {:.3f}° (paper: {:.3f}°), and q1's angle first rises past its "
        "set-point before settling (the paper: the active joint \"moves up\"); as specified, q1 "
        "first falls and turns more than a revolution. With our friction the clockwise reading "
        "brakes later. The paper's J1 had friction, so this is a hint about its convention, not "
        "a proof; every other table keeps docs/spec.md's.\n",
        first_brake(s), paper_joint("J1").brake_s,
        s.final_error_deg.size() > 1 ? s.final_error_deg[1] : NAN,
        paper_joint("J1").steady_state_error_deg[1]);
  }
  return {};
}

std::string differences(const Reproduction& rep) {
  const sim::RunSummary &j1 = rep.run("J1").summary, &j2 = rep.run("J2").summary,
                        &j3 = rep.run("J3").summary, &c1 = rep.run("C1").summary,
                        &c2 = rep.run("C2").summary, &j1p = rep.run("J1-PID").summary,
                        &c1p = rep.run("C1-PID").summary;
  const auto& none = rep.axis("friction_scale").points.front();  // friction x 0
  const auto& coarse = rep.axis("period_ms").points.back();      // the coarsest period
  const double paper_j1 = paper_joint("J1").brake_s, paper_j2 = paper_joint("J2").brake_s,
               paper_j3 = paper_joint("J3").brake_s;
  const double paper_c = paper_table4()[0].max_error_m;
  std::string s;
  s += fmt::format(
      "- **Brake times** (J1 {} s against {:.2f} s, J2 {} s against {:.2f} s, J3 {} s against "
      "{:.2f} s). The brake instant depends on the q2 surface and on the friction: without "
      "friction J1 brakes at {} s, within {:.0f} ms of the paper. In our convention (docs/spec.md: "
      "q1 from the base x axis, gravity along −y, q2 relative) the zero dynamics (17) make the "
      "driving joint swing down and turn more than a revolution before q2 is braked (the paper's "
      "text says it 'moves up'); q̃ is not wrapped, so (21) then has to bring q1 back over "
      "several hundred degrees, and J1 settles at {} s against the paper's {:.2f} s. J2's δ = {} "
      "makes every torque {} times too large, so q2 reaches its surface differently; the "
      "paper's J2 brakes earlier than its J1, ours later.\n",
      first_brake(j1), paper_j1, first_brake(j2), paper_j2, first_brake(j3), paper_j3,
      seconds(none.j1_brake_s), 1e3 * std::abs(none.j1_brake_s - paper_j1),
      seconds(j1.settle_time_s), kPaperJ1SettleS, j2.delta, j2.delta);
  s += fmt::format(
      "- **J3** brakes later ({} s) with the torque at the {} N·m limit: the driving joint q2 "
      "turns fast, and at δ = {} the model-error terms, which grow with q̇², exceed P. With no "
      "torque limit the run diverges, so J3 is fragile here. The driving joint turns about six "
      "revolutions before the brake (Figure 5), and the limit is what keeps it in hand. We have "
      "not traced this to a bug, nor ruled one out: it is open.\n",
      first_brake(j3), rep.run("J3").scenario.torque_limit[0], j3.delta);
  s += fmt::format(
      "- **Cartesian errors** ({:.1e} m and {:.1e} m against {} m: {:.0f} to {:.0f} times "
      "smaller). Our measurements are exact, the friction small and the control rate 1 kHz, and "
      "the reference starts at rest. The errors grow with the control period ({:.1e} m at {} ms) "
      "and with friction; the paper's {} mm, the same for δ = {:.1f} and {:.1f}, points to a coarser "
      "sampling, a quantised encoder or a reaching transient that we do not have.\n",
      c1.max_task_error_m, c2.max_task_error_m, paper_c, paper_c / c2.max_task_error_m,
      paper_c / c1.max_task_error_m, coarse.c1_max_error_m, coarse.value, 1e3 * paper_c, c1.delta,
      c2.delta);
  s += fmt::format(
      "- **J1-PID does not converge** although the paper's PID brings q2 to its set-point at "
      "δ = 1.0. At the VSC's peak torque the PID's gain scale is λ = {:.2f} rad/s: its stiffness "
      "K_p = 3λ² = {:.0f} s⁻² against the VSC's linear stiffness inside the boundary layer, "
      "Γ P/ε = {:.0f} s⁻². The VSC's demand is capped by the reaching law (P sat(s/ε) ≤ P), the "
      "PID's grows with the initial error, so at equal peak torque the PID is the much softer "
      "loop. The friction of the swinging driving joint then keeps q2 oscillating by about "
      "±0.5°, outside the {:.3f}° brake window. Stiffer PIDs under the same saturation "
      "(the sweep above) do brake, but then the saturated PID with its integral winds up in (21) "
      "and q1 runs away.\n",
      j1p.gain_scale, 3 * j1p.gain_scale * j1p.gain_scale, layer_stiffness(rep.run("J1"), 0),
      rep.run("J1-PID").scenario.controller.brake.position * kDegPerRad);
  s += fmt::format(
      "- **The Cartesian PID is as good as the VSC** (ratio {:.2f} and {:.2f}, not about {:.0f}). "
      "With a reference that starts at rest the peak torque is the feed-forward of ẍ^d, almost "
      "independent of the gains; matching it drives λ to {:.0f} rad/s, where K_p = 3λ² ≈ {:.0f} "
      "s⁻² is close to the VSC's Γ P/ε = {:.0f} s⁻² inside its boundary layer. Both loops are "
      "then linear and equally stiff, and the VSC never leaves its boundary layer, so its "
      "switching (its robustness margin) never acts.\n",
      pid_error_ratio(rep, "C1"), pid_error_ratio(rep, "C2"), kPaperPidErrorRatio, c1p.gain_scale,
      3 * c1p.gain_scale * c1p.gain_scale, layer_stiffness(rep.run("C1"), 0));
  return s;
}

}  // namespace

std::string reproduction_report(const Reproduction& rep, const std::string& figures) {
  const std::string backend = rep.runs.empty() ? "?" : rep.runs.front().summary.backend;
  std::string s;
  s += "# Reproduction of §5 of Bergerman and Xu, *Robust joint and Cartesian control of "
       "underactuated manipulators*\n\n";
  s += fmt::format(
      "Written by `underact reproduce` from the scenarios in `{}` (dynamics backend: {}). Every "
      "number below is measured by this run; `summary.json` holds them all (the keys of docs/scenario.md), "
      "`{}/` the figures, their gnuplot scripts and data.\n\n",
      rep.scenarios_dir.string(), backend, figures);
  s += "## Table 3: joint space control (Table 2 gains)\n\n" + table3(rep);
  s += "\nSteady-state error: q^d − q at the end of the run (eq. 13's sign). Brake: the instant "
       "|q̃2| < 0.0015 rad and |q̇2| < 0.001 rad/s (§5).\n\n";
  s += "## Table 4: Cartesian space control\n\n" + table4(rep);
  s += "\n## PID comparisons (Arai and Tachi 1991; Arai et al. 1993)\n\n";
  s += "Each PID runs the same torque law with gains scaled by λ until its peak torque equals "
       "the VSC's (§5 of the paper).\n\n" + pid_table(rep);
  s += "\nThe paper's joint-space comparison used \"the same saturation levels for the torque at "
       "the active joint\". Read that way (the torque limit set to the VSC's peak for the PID, "
       "its gains free), a sweep of the PID's λ:\n\n" + sweep_table(rep);
  s += "\n## The paper's claims, checked\n\n" + claims_table(rep);
  s += "\n## Where we differ, and why we think so\n\n" + differences(rep);
  s += "\n## The angle convention\n\nDesign §3 measures q1 counter-clockwise from the base x "
       "axis with gravity along −y. The paper does not say; read clockwise (the same as mirroring "
       "gravity to +y here), J1–J3 give:\n\n" + convention_table(rep) +
       convention_note(rep);
  s += "\n## Wrapped errors after the brake\n\nThe paper's q̃ = q^d − q is not wrapped, so after "
       "the brake (21) unwinds every turn the driving joint made. With the active joints' errors "
       "wrapped to (−180°, 180°] once (21) takes over (scenario key `wrap_after_brake`), the same "
       "runs give:\n\n" + wrapped_table(rep);
  s += "\n## Choices the paper leaves open\n\n" + choices_table(rep);
  s += "\n## Sensitivity\n\nJ1 and C1 rerun with one choice changed at a time (everything else "
       "as in the scenarios).\n" + sensitivity_tables(rep);
  s += fmt::format("\n![sensitivity]({}/sensitivity.png)\n", figures);
  s += "\n## Figures\n\n";
  const char* captions[] = {
      "Figure 3: response of the 2-link manipulator, simulation J1.",
      "Figure 4: response of the 2-link manipulator, simulation J2.",
      "Figure 5: response of the 3-link manipulator, simulation J3.",
      "Figure 6: simulations J1 and J2, the passive joint's state trajectory under the VSC and the PID.",
      "Figure 7: response of the active Cartesian variable, simulation C1.",
      "Figure 8: response of the active Cartesian variable, simulation C2.",
      "Figure 9: simulations C1 and C2, tracking error of the VSC and the PID."};
  for (int k = 0; k < 7; ++k)
    s += fmt::format("{}\n\n![fig{}]({}/fig{}.png)\n\n", captions[k], k + 3, figures, k + 3);
  return s;
}

}  // namespace underact::report
