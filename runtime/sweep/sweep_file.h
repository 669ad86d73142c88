// A sweep file (sweeps/*.yaml, docs/sweep.md): base scenarios and axes that name scenario keys
// by path (key_path.h), each a list, a range, scale factors or a random distribution, combined
// as a grid or one axis at a time (the case space, case_space.h). Loading reads and checks the
// file (its keys, its axes, its figures, its base scenarios, and every distinct axis value on
// every base scenario) and fingerprints it; a value the scenario rejects is rethrown at the
// sweep file's line and column.
#pragma once

#include <optional>
#include <string>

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

}  // namespace underact::sweep
