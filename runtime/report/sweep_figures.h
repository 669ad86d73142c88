// The figures of a sweep (its `figures:` list, docs/sweep.md), drawn with gnuplot
// (gnuplot.h): a heat map of a summary field over two axes (the mean over the cases of each
// cell: for `converged`, the share that converged, failed cases counted as not converged), one
// panel per scenario, and the success rate against one axis, one line per scenario.
#pragma once

#include <filesystem>
#include <vector>

#include "runtime/report/gnuplot.h"
#include "runtime/sweep/outputs.h"

namespace underact::report {

/// The figures of `sweep`, with the CSV files they read written into `dir`/data/ (the scripts
/// are the caller's to write into `dir`: gnuplot_script).
std::vector<Figure> sweep_figures(const sweep::Sweep& sweep, const sweep::CaseTable& table,
                                  const std::filesystem::path& dir);

}  // namespace underact::report
