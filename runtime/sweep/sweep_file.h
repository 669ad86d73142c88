// A sweep file (sweeps/*.yaml, docs/sweep.md): base scenarios and axes that name scenario keys
// by path (key_path.h), each a list, a range, scale factors or a random distribution, combined
// as a grid or one axis at a time (the case space, case_space.h). Loading reads and checks the
// file (its keys, its axes, its figures, its base scenarios, and every distinct axis value on
// every base scenario) and fingerprints it; a value the scenario rejects is rethrown at the
// sweep file's line and column.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "runtime/sweep/case_space.h"

namespace underact::sweep {

struct SweepOptions {
  /// When set, every base scenario is read from this folder under its own file name (what
  /// `reproduce --scenarios DIR` does with the sensitivity sweep).
  std::optional<std::string> scenarios_dir;
};

/// Loads and checks a sweep file: its keys, its axes, its base scenarios, and every distinct
/// axis value (on every base scenario). Random draws are checked by check_cases.
Sweep load_sweep(const std::string& path, const SweepOptions& options = {});

/// The values of a range: `count` evenly spaced from `from` to `to` (both included), each
/// rounded to 15 significant digits (the last `to` exactly).
std::vector<AxisValue> range_values(double from, double to, long count);

/// A base scenario from its file's text: read and checked by the scenario's reader (a mistake is
/// its SpecError), with the VSC scenario a PID's match_peak_torque names.
BaseScenario base_scenario(const std::string& file, const std::string& text);

/// Adds a base scenario to `sweep` (a second of one name is an error at `where`) and returns
/// the fingerprint hash `h` extended by its text.
std::uint64_t add_scenario(Sweep& sweep, BaseScenario base, const description::Node& where,
                           std::uint64_t h);

/// Completes a sweep whose scenarios and axes are set: checks the case count (an error at
/// `axes`), builds every listed axis value on every base scenario (a value a scenario rejects is
/// an error at the value's node) and sets the fingerprint from `h` (the hash of the sweep's own
/// text and its scenarios'), its cases and every robot file they read.
void seal_sweep(Sweep& sweep, std::uint64_t h, const description::Node& axes);

}  // namespace underact::sweep
