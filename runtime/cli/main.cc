// underact: the runtime's command line (docs/cli.md).
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <iostream>

#include "description/yaml_node.h"
#include "runtime/cli/check_command.h"
#include "runtime/cli/cli_error.h"
#include "runtime/cli/eval_command.h"
#include "runtime/cli/excite_command.h"
#include "runtime/cli/export_command.h"
#include "runtime/cli/identify_command.h"
#include "runtime/cli/linearize_command.h"
#include "runtime/cli/reproduce_command.h"
#include "runtime/cli/score_command.h"
#include "runtime/cli/simulate_command.h"
#include "runtime/cli/sweep_command.h"
#include "runtime/cli/uarm_command.h"
#include "runtime/model/kernel_cache.h"

int main(int argc, char** argv) {
  using namespace underact;
  CLI::App app{"underact: simulate and control underactuated planar manipulators"};
  app.require_subcommand(1);

  // The SPEC argument of eval, check and export.
  const char* const kSpecHelp =
      "robot spec: YAML, a URDF (.urdf, .xml) or a URDF overlay (docs/spec.md)";
  cli::EvalOptions eval;
  auto* eval_cmd = app.add_subcommand(
      "eval", "Print M, b, x, J, Jdot*qd and the torque laws at one state as JSON");
  eval_cmd->add_option("SPEC", eval.spec_path, kSpecHelp)->required();
  eval_cmd->add_option("--q", eval.q, "joint angles, rad: a,b,...")->required();
  eval_cmd->add_option("--qd", eval.qd, "joint velocities, rad/s: a,b,...")->required();
  eval_cmd->add_option(
      "--qc-dd", eval.qc_dd,
      "eq. (20): accelerations of q_c, rad/s^2 (control.controlled order; default 0)");
  eval_cmd->add_option("--qa-dd", eval.qa_dd,
                       "eq. (21): accelerations of the actuated joints, rad/s^2 (default 0)");
  eval_cmd->add_option(
      "--xa-dd", eval.xa_dd,
      "eq. (12): accelerations of x_a, m/s^2 or rad/s^2 (control.cartesian order; default 0)");
  eval_cmd->add_option("--backend", eval.backend, "numeric or generated (default: best available)");
  std::string kernels_file;
  eval_cmd->add_option("--kernels", kernels_file,
                       "use the kernels of this object (underact-gen --shared) for the spec");

  cli::IdentifyOptions identify;
  auto* identify_cmd = app.add_subcommand(
      "identify", "Identify the arm's base parameters (inertial, friction) from its logs");
  identify_cmd->add_option("--robot", identify.robot, kSpecHelp)->required();
  identify_cmd
      ->add_option("--log", identify.logs,
                   "a log: underact simulate's trajectory.csv or underact uarm's "
                   "(repeat for more)")
      ->required();
  identify_cmd->add_option("--validate", identify.validate,
                           "a log to print the identified model's relative torque error on");
  identify_cmd->add_option("--cutoff", identify.cutoff_hz,
                           "the zero-phase filter's cutoff, Hz (0: none; default 20)");
  identify_cmd->add_option("--min-speed", identify.min_speed,
                           "drop a joint's rows where it is slower than this, rad/s or m/s "
                           "(friction near rest is not modelled; default 0.05)");
  identify_cmd->add_option("--out", identify.out,
                           "write the spec with a full, physically consistent parameter set "
                           "reproducing the base parameters (for a URDF robot: an overlay)");
  identify_cmd->add_option("--backend", identify.backend,
                           "numeric or generated (default: generated where it has the regressor)");
  identify_cmd
      ->add_option("--gravity", identify.gravity,
                   "the gravity the logs ran under, m/s^2: gx,gy (planar) or gx,gy,gz (spatial); "
                   "default the spec's (a U-ARM experiment's is 0,0)")
      ->delimiter(',');
  identify_cmd->add_option("--figure", identify.figure,
                           "draw FILE.png with gnuplot: the torques predicted against the logged "
                           "(on --validate's log, else the first) and the base parameters against "
                           "the reference");
  identify_cmd->add_option("--truth", identify.truth,
                           "the figure's reference: a robot description of the same joints (a "
                           "simulated plant's) whose base parameters are the truth (default: "
                           "--robot's, labelled spec)");
  cli::ExciteOptions excite;
  auto* excite_cmd =
      app.add_subcommand("excite",
                         "Write an exciting run for identification: a scenario of Fourier series "
                         "optimised for the regressor's condition number");
  excite_cmd->add_option("--robot", excite.robot, kSpecHelp)->required();
  excite_cmd->add_option("--out", excite.out, "the scenario to write (YAML)")->required();
  excite_cmd->add_option("--duration", excite.request.duration, "the run, s (default 10)");
  excite_cmd->add_option("--harmonics", excite.request.harmonics,
                         "harmonics of each actuated joint's series (default 4)");
  excite_cmd->add_option("--base-frequency", excite.request.base_hz,
                         "the series' base frequency, Hz (default 0.2)");
  excite_cmd->add_option("--seed", excite.request.seed, "seed of the random starts (default 1)");
  excite_cmd->add_option("--restarts", excite.request.restarts, "random starts (default 4)");
  excite_cmd->add_option("--iterations", excite.request.iterations,
                         "Nelder-Mead iterations per start (default 200)");
  excite_cmd->add_option("--max-speed", excite.request.max_speed,
                         "speed limit of every actuated joint, rad/s or m/s (default 2)");
  excite_cmd->add_option("--max-passive-speed", excite.request.max_passive_speed,
                         "speed limit of every passive joint, rad/s or m/s (default 12)");
  excite_cmd->add_option("--max-torque", excite.request.max_torque,
                         "torque limit of actuated joints without the spec's torque_limit, N m "
                         "(default 5)");
  excite_cmd->add_option("--range-deg", excite.request.range_deg,
                         "an actuated joint without limits stays within this of its offset, deg "
                         "(default 90)");
  excite_cmd
      ->add_option("--initial-deg", excite.request.initial_deg,
                   "n values: the actuated joints' offsets and the passive joints' start, "
                   "deg (default: the limits' middle, else 0)")
      ->delimiter(',');
  excite_cmd->add_option("--kp", excite.request.kp,
                         "the scenario's tracking gain K_p, 1/s^2 (default 400)");
  excite_cmd->add_option("--kd", excite.request.kd,
                         "the scenario's tracking gain K_d, 1/s (default 40)");
  excite_cmd
      ->add_option("--gravity", excite.request.gravity,
                   "the gravity the run will play under, m/s^2: gx,gy (planar) or gx,gy,gz "
                   "(spatial), written into the scenario; default the spec's (a U-ARM's is 0,0)")
      ->delimiter(',');
  cli::LinearizeOptions linearize;
  auto* linearize_cmd = app.add_subcommand(
      "linearize", "Print the linearisation A, B (actuated inputs) about one state as JSON");
  linearize_cmd->add_option("SPEC", linearize.spec_path, kSpecHelp)->required();
  linearize_cmd->add_option("--q", linearize.q, "joint positions, rad (m): a,b,...")->required();
  linearize_cmd->add_option("--qd", linearize.qd,
                            "joint velocities, rad/s (m/s): a,b,... (default 0)");
  linearize_cmd->add_option("--tau", linearize.tau,
                            "torques of the actuated joints, N m: a,b,... (default 0)");
  linearize_cmd->add_option("--braked", linearize.braked,
                            "also the system with these passive joints locked: names or numbers");
  linearize_cmd->add_option("--dt", linearize.dt,
                            "the zero-order-hold discrete system with this period, s");
  linearize_cmd->add_option("--backend", linearize.backend,
                            "numeric or generated (default: best available)");
  linearize_cmd->add_option("--kernels", kernels_file,
                            "use the kernels of this object (underact-gen --shared "
                            "--derivatives) for the spec");

  cli::CheckOptions check;
  auto* check_cmd = app.add_subcommand(
      "check", "Rank every choice of q_c (and x_a) by the coupling eqs. (17), (20), (12) invert");
  check_cmd->add_option("SPEC", check.spec_path, kSpecHelp)->required();
  check_cmd->add_option("--samples", check.samples, "joint configurations sampled (default 2000)");
  check_cmd->add_option("--seed", check.seed, "seed of the sampling (default 20260101)");
  check_cmd->add_flag("--json", check.json, "print JSON instead of the tables");
  check_cmd->add_option(
      "--scenario", check.scenario_path,
      "also simulate this joint-space scenario (its robot: SPEC) under every q_c");
  cli::ExportOptions export_options;
  auto* export_cmd =
      app.add_subcommand("export", "Write the arm as a MuJoCo model (MJCF), for MuJoCo's viewer");
  export_cmd->add_option("SPEC", export_options.spec_path, kSpecHelp)->required();
  export_cmd->add_option("--mjcf", export_options.mjcf_path, "the MJCF file to write")->required();

  cli::SimulateOptions simulate;
  auto* simulate_cmd =
      app.add_subcommand("simulate", "Run one scenario; write trajectory.csv and summary.json");
  simulate_cmd->add_option("SCENARIO", simulate.scenario_path, "scenario (YAML)")->required();
  simulate_cmd->add_option("--out", simulate.out_dir, "output folder (default: runs/NAME)");
  simulate_cmd->add_option("--backend", simulate.backend,
                           "numeric or generated (default: generated, numeric if that fails)");
  simulate_cmd->add_flag("--require-convergence", simulate.require_convergence,
                         "exit 3 when the run does not converge (for scripts)");
  simulate_cmd->add_flag("--animate", simulate.animate,
                         "also draw the arm's motion as DIR/motion.gif with gnuplot (a stick "
                         "figure, 20 frames per simulated second up to 200; docs/scenario.md)");
  simulate_cmd->add_option("--kernels", kernels_file,
                           "use the kernels of this object (underact-gen --shared) for the robot");

  cli::ReproduceOptions reproduce;
  reproduce.scenarios_dir = UNDERACT_SCENARIOS_DIR;
  auto* reproduce_cmd = app.add_subcommand(
      "reproduce", "Run the paper's simulations; write report.md, summary.json and figures/");
  reproduce_cmd->add_option("--out", reproduce.out_dir, "output folder (default: out)");
  reproduce_cmd->add_option("--scenarios", reproduce.scenarios_dir,
                            "folder of J1.yaml ... C2-PID.yaml (default: the source tree's)");
  reproduce_cmd->add_option("--gnuplot", reproduce.gnuplot,
                            "the gnuplot program (default: gnuplot)");
  reproduce_cmd->add_flag("--animate", reproduce.animate,
                          "also draw each run's motion as figures/NAME-motion.gif");
  reproduce.criteria = UNDERACT_DEFAULT_CRITERIA;
  reproduce_cmd->add_flag("--score", reproduce.score,
                          "also score each VSC's robustness against its PID's (and L1's; "
                          "docs/score.md)");
  reproduce_cmd->add_option("--criteria", reproduce.criteria,
                            "the score's criteria file (default: scores/realaigym-v2.yaml)");
  cli::SweepCommandOptions sweep;
  auto* sweep_cmd = app.add_subcommand(
      "sweep", "Run a sweep's cases in parallel; write cases.csv, summary.json and figures/");
  sweep_cmd->add_option("SWEEP", sweep.sweep_path, "sweep file (YAML, docs/sweep.md)")->required();
  sweep_cmd->add_option("--out", sweep.out_dir, "output folder (default: runs/NAME)");
  sweep_cmd->add_option(
      "--threads", sweep.threads,
      "threads (default 0: every core; under mpirun: the cores / the ranks here)");
  sweep_cmd->add_flag("--resume", sweep.resume, "skip the cases in the output folder's journal");
  sweep_cmd->add_option(
      "--journal-block", sweep.journal_block,
      "cases per journal block, flushed and fsync'ed (default 64; also every second)");
  sweep_cmd->add_option("--gnuplot", sweep.gnuplot, "the gnuplot program (default: gnuplot)");

  cli::ScoreCommandOptions score;
  score.criteria = UNDERACT_DEFAULT_CRITERIA;
  auto* score_cmd = app.add_subcommand(
      "score",
      "Score controllers' robustness, one criterion at a time; write score.json, "
      "score.csv and figures/");
  score_cmd->add_option("SCENARIO", score.scenarios, "scenario files (YAML, docs/scenario.md)")
      ->required();
  score_cmd->add_option("--criteria", score.criteria,
                        "criteria file (default: RealAIGym v2's, scores/realaigym-v2.yaml)");
  score_cmd->add_option("--out", score.out_dir, "output folder (default: runs/score-NAME)");
  score_cmd->add_option(
      "--threads", score.threads,
      "threads (default 0: every core; under mpirun: the cores / the ranks here)");
  score_cmd->add_flag("--resume", score.resume, "skip the runs in the output folder's journal");
  score_cmd->add_option(
      "--journal-block", score.journal_block,
      "runs per journal block, flushed and fsync'ed (default 64; also every second)");
  score_cmd->add_option("--gnuplot", score.gnuplot, "the gnuplot program (default: gnuplot)");

  cli::UarmOptions uarm;
  auto* uarm_cmd = app.add_subcommand(
      "uarm", "Run a U-ARM experiment on the real-time controller; write log.csv and summary.json");
  uarm_cmd->add_option("--experiment", uarm.experiment, "EJ1, EJ2, EJ3 (experiments/) or a file")
      ->required();
  uarm_cmd->add_option("--hardware", uarm.hardware, "the arm: virtual (default)");
  uarm_cmd->add_option("--duration", uarm.duration,
                       "controlled phase, s (default: the experiment's)");
  uarm_cmd->add_option("--out", uarm.out_dir, "output folder (default: runs/NAME)");
  uarm_cmd->add_flag("--require-convergence", uarm.require_convergence,
                     "exit 3 when the run ends safely but does not converge (for scripts)");
  uarm_cmd->add_option("--clock", uarm.clock,
                       "real (default: threads on CLOCK_MONOTONIC) or simulated (deterministic)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "underact: error: " << e.what() << "\n";
    return cli::kExitBadInput;
  }

  // Kernels for arms that are not compiled in are generated, compiled and cached on first use
  // (runtime/model/kernel_cache.h).
  // `linearize` asks for their derivative kernels too (docs/linearization.md).
  model::set_kernel_options({true, kernels_file, "", static_cast<bool>(*linearize_cmd)});
  try {
    if (*eval_cmd) cli::run_eval(eval, std::cout);
    if (*linearize_cmd) cli::run_linearize(linearize, std::cout);
    if (*identify_cmd) cli::run_identify(identify, std::cout);
    if (*excite_cmd) cli::run_excite(excite, std::cout);
    if (*check_cmd) cli::run_check(check, std::cout);
    if (*export_cmd) cli::run_export(export_options, std::cout);
    if (*simulate_cmd) return cli::run_simulate(simulate, std::cout, std::cerr);
    if (*reproduce_cmd) cli::run_reproduce(reproduce, std::cout);
    if (*sweep_cmd) return cli::run_sweep_command(sweep, std::cout);
    if (*score_cmd) return cli::run_score_command(score, std::cout);
    if (*uarm_cmd) return cli::run_uarm(uarm, cli::install_stop_handlers(), std::cout, std::cerr);
  } catch (const description::SpecError& e) {
    std::cerr << e.what() << "\n";
    return cli::kExitBadInput;
  } catch (const cli::UsageError& e) {
    std::cerr << "underact: error: " << e.what() << "\n";
    return cli::kExitBadInput;
  } catch (const model::KernelError& e) {
    std::cerr << "underact: " << (e.bad_input() ? "error: " : "failure: ") << e.what() << "\n";
    return e.bad_input() ? cli::kExitBadInput : cli::kExitFailure;
  } catch (const std::exception& e) {
    std::cerr << "underact: failure: " << e.what() << "\n";
    return cli::kExitFailure;
  }
  return cli::kExitOk;
}
