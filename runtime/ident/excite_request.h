// What a user asks of an exciting run (`underact excite`'s flags, Python's underact.excite
// keywords, docs/identification.md "Exciting runs") and what both make of it: the optimiser's
// options from the request and the spec's limits, checked, the optimised run, and the scenario
// `underact simulate` and `underact uarm` run. One piece of code for the command and Python;
// only the option names in the messages differ (OptionStyle).
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "description/robot_spec.h"
#include "runtime/ident/excitation.h"

namespace underact::ident {

/// How a message names an option: the command's flag (`--max-speed`) or Python's keyword
/// (`max_speed`).
enum class OptionStyle { flag, keyword };

/// The option `name` (the flag without its dashes, "max-speed") in `style`.
std::string option_name(const char* name, OptionStyle style);

/// The options of an exciting run, in the units a user gives them.
struct ExciteRequest {
  double duration = 10.0;           ///< s
  int harmonics = 4;                ///< per actuated joint
  double base_hz = 0.2;             ///< the series' base frequency (base-frequency)
  double seed = 1;                  ///< a whole number >= 0 (the random starts)
  int restarts = 4;                 ///< random starts
  int iterations = 200;             ///< Nelder-Mead iterations per start
  double max_speed = 2.0;           ///< rad/s (m/s) of every actuated joint
  double max_passive_speed = 12.0;  ///< rad/s (m/s) of every passive joint
  double max_torque = 5.0;          ///< N m of an actuated joint whose spec has no torque_limit
  double range_deg = 90.0;          ///< half the range of an actuated joint without limits
  std::vector<double> initial_deg;  ///< n or empty: the actuated series' offsets, the passive start
  double kp = 400.0, kd = 40.0;     ///< the tracking gains of the scenario's controller
  /// The gravity the run will play under, m/s² in the base frame (2 values planar, 3 spatial):
  /// the optimisation's and the scenario's `gravity:`; empty: the spec's.
  std::vector<double> gravity;
};

/// A request that cannot be run: an option out of range, or no run within the limits. what()
/// names the option in the caller's style ("--duration: -1 is not in (0, 10000]").
class ExciteRequestError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// The optimiser's options for `spec`: the request's, checked, with each joint's position
/// limits (the spec's, else range-deg about an actuated joint's offset), speed limit, torque
/// limit (the spec's, else max-torque) and friction. Throws ExciteRequestError.
ExcitationOptions excitation_options(const ExciteRequest& request,
                                     const description::RobotSpec& spec, OptionStyle style);

/// An optimised exciting run and the scenario that plays it.
struct ExciteResult {
  ExcitationOptions options;  ///< what the optimiser ran on (the limits in SI units)
  Excitation excitation;      ///< the best run: its coefficients, condition number and peaks
  std::string backend;        ///< the model's ("generated", "numeric")
  double seconds = 0;         ///< the optimisation's wall time
  /// The scenario (YAML): controller trajectory, each actuated joint's Fourier series, the
  /// tracking gains; `robot:` the spec's path relative to the scenario's folder where they
  /// share more than the root, else absolute.
  std::string scenario;
};

/// Optimises the exciting run of `spec` for `request` (on the spec's own model under the
/// request's gravity: generated where it has the regressor, else numeric) and writes its scenario's
/// text for a file at `scenario_path` (its folder anchors `robot:`; empty: the current folder).
/// Throws ExciteRequestError for a bad request, a robot without an actuated joint, or when no run
/// within the limits is found (naming the joint and the limit the best run exceeds most).
ExciteResult excite(const description::RobotSpec& spec, const ExciteRequest& request,
                    OptionStyle style, const std::string& scenario_path);

}  // namespace underact::ident
