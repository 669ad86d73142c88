// The figures of the reproduction report (the paper's Figures 3-9 and the sensitivity plot) as
// gnuplot Figures over CSV data files: DIR/data/NAME.csv holds a run's trajectory (the columns
// of trajectory.csv, every `stride`-th row), DIR/data/sensitivity_KEY.csv one sensitivity axis.
#pragma once

#include <filesystem>
#include <vector>

#include "runtime/report/gnuplot.h"
#include "runtime/report/reproduction.h"

namespace underact::report {

/// Writes the data files under `figures_dir`/data (the folder must exist).
void write_figure_data(const Reproduction& rep, const std::filesystem::path& figures_dir,
                       int stride = 5);

/// fig3 ... fig9 and sensitivity, then f1, f1-pid and f2 (the runs beyond the paper), reading
/// the files of write_figure_data.
std::vector<Figure> reproduction_figures(const Reproduction& rep);

}  // namespace underact::report
