// The figures of a robustness score (docs/score.md), drawn with gnuplot (gnuplot.h): `score`,
// one bar per criterion (and the total) per scenario, and `curves`, the success rate against
// each criterion's values (one panel per axis: the model's per link and parameter), one line per
// scenario.
#pragma once

#include <filesystem>
#include <vector>

#include "runtime/io/json.h"
#include "runtime/report/gnuplot.h"

namespace underact::report {

/// The figures of a score.json (sweep/score.h), with the CSV files they read written into
/// `dir`/data/ (the scripts are the caller's to write into `dir`: gnuplot_script).
std::vector<Figure> score_figures(const io::Json& score, const std::filesystem::path& dir,
                                  const std::string& source = "underact score");

}  // namespace underact::report
