// A sweep's case space: base scenarios and axes (each a list, a range, scale factors or a random
// distribution over scenario keys, key_path.h), combined as a grid (the outer product, times
// `samples` draws of the random axes) or one axis at a time, and the case of every index. Every
// case is one scenario: the base scenario's YAML document with the case's values written in,
// read by the scenario's own reader (sim::read_scenario), so its checks and messages are the
// scenario's; an error is rethrown at the sweep file's line and column.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "description/yaml_node.h"
#include "runtime/sim/scenario.h"

namespace underact::sweep {

enum class AxisKind { list, range, scale, uniform, normal };
/// "list", "range", "scale", "uniform", "normal".
const char* axis_kind_name(AxisKind kind);

enum class Combine { grid, one_at_a_time };
const char* combine_name(Combine combine);

/// One value of an axis: the YAML text written into the scenario, and its number (NaN when the
/// text is not a number, e.g. `delta_on: controller`). Scale axes hold the factor.
struct AxisValue {
  std::string text;
  double number = std::numeric_limits<double>::quiet_NaN();
};

struct Axis {
  std::string label;              ///< its column in cases.csv: `label:`, else the key path
  std::vector<std::string> keys;  ///< the scenario keys it sets (several: set together)
  AxisKind kind = AxisKind::list;
  std::vector<AxisValue> values;          ///< list and range values, scale factors
  double a = 0.0, b = 0.0;                ///< uniform [a, b]; normal: mean a, standard deviation b
  std::optional<description::Node> node;  ///< the axis in the sweep file (for messages)
  std::vector<description::Node> value_nodes;  ///< per value (list, scale); one for the rest
  /// Keys written with every value of this axis (not when it is left alone): the settings a
  /// value needs beside it, as `perturbation.pulses` beside `perturbation.seed` in a score.
  std::vector<std::pair<std::string, std::string>> with;

  bool random() const { return kind == AxisKind::uniform || kind == AxisKind::normal; }
  /// Where a message about value `k` points.
  const description::Node& where(int k) const;
};

/// A base scenario: its file, the name its cases carry and its YAML document. A PID that matches
/// a VSC's peak torque keeps the VSC's document too: each case's VSC runs under the case's values
/// of the axes outside `controller` (see docs/sweep.md).
struct BaseScenario {
  std::string file, name;
  YAML::Node doc;
  std::string matched_file;  ///< match_peak_torque's scenario, or empty
  YAML::Node matched_doc;
};

/// Which figures to draw (drawn by report/sweep_figures.h).
struct FigureSpec {
  enum Kind { heatmap, success } kind = heatmap;
  std::string x, y;                 ///< axis labels (y: heat maps only)
  std::string value = "converged";  ///< a summary field (heat maps)
  std::optional<description::Node> node;
};

/// The inputs of one case.
struct CaseInputs {
  long index = 0;
  int scenario = 0;               ///< into Sweep::scenarios
  std::vector<int> value_index;   ///< per axis: the value's index, -1 if random or not varied
  std::vector<AxisValue> values;  ///< per axis: empty text where the axis is not varied (OAT)
  long sample = -1;               ///< the random draw, -1 without random axes
};

struct Sweep {
  std::string file, name;
  std::vector<BaseScenario> scenarios;
  std::vector<Axis> axes;
  Combine combine = Combine::grid;
  long samples = 0;  ///< draws of the random axes per grid point (0: no random axis)
  std::uint64_t seed = 1;
  std::vector<FigureSpec> figures;
  /// 16 hex digits over the sweep file, its scenarios' text, its cases and the text of every
  /// robot file a case reads (a spec, a URDF, an overlay and its URDF).
  std::string fingerprint;

  long case_count() const;
  CaseInputs inputs(long index) const;
  /// The scenario of a case (and, for a matching PID, its VSC in match_peak_torque). A value the
  /// scenario rejects is a SpecError at the sweep file's axis: `FILE:LINE:COL: error: PATH: …`
  /// with the scenario's own message.
  sim::Scenario scenario(const CaseInputs& inputs) const;
  /// Index of the axis labelled `label`, or -1.
  int axis_index(const std::string& label) const;
};

/// An axis value from a number: its shortest text and the number.
AxisValue number_value(double v);

/// The scenario of one base under the values of `inputs` (axes with empty text are left alone);
/// errors point at axis `blame` (-1: the case as a whole, at the `axes` key).
sim::Scenario build_case(const Sweep& sweep, const CaseInputs& inputs, int blame);

/// Builds the scenario of every case (random draws included) and throws the first (lowest
/// index) error, so that a bad value stops the sweep before anything runs. `threads` as in
/// runner.h (0: all cores).
void check_cases(const Sweep& sweep, int threads = 0);

/// The seed of random draw `sample`: a mix of the sweep's seed and the sample's index, so a
/// draw does not depend on which thread or rank runs it.
std::uint64_t sample_seed(std::uint64_t seed, long sample);

}  // namespace underact::sweep
