// Figures through gnuplot: a Figure (panels of line series read from CSV files with a header
// row, plus vertical marks) becomes a self-contained gnuplot script that draws NAME.png with the
// pngcairo terminal; run_gnuplot runs such scripts in the folder that holds them and their data,
// so the folder can be moved and re-plotted by hand (`gnuplot NAME.gp`).
#pragma once

#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "runtime/io/process.h"

namespace underact::report {

/// One curve: columns of a CSV file. `x` and `y` are gnuplot `using` expressions, e.g.
/// `"t"` or `(column("q1")*180/pi)`.
struct PlotSeries {
  std::string file;  ///< relative to the figure's folder
  std::string x, y;
  std::string title;
  std::string style = "lines lw 2";  ///< what follows `with`
};

/// A dashed vertical line at x, labelled at the top of the panel.
struct PlotMark {
  double x = 0.0;
  std::string label;
};

struct PlotPanel {
  std::string title, xlabel, ylabel;  ///< labels carry their units: "t (s)"
  std::vector<PlotSeries> series;
  std::vector<PlotMark> marks;
  std::vector<std::string> settings;  ///< extra gnuplot lines, e.g. "set logscale y"
  std::string key = "top right";      ///< where the legend goes
};

struct Figure {
  std::string name;   ///< file stem: NAME.gp draws NAME.png
  std::string title;  ///< over all panels
  std::vector<PlotPanel> panels;
  int columns = 1;                            ///< panels per row
  int width = 1000, height = 700;             ///< pixels
  std::string source = "underact reproduce";  ///< the command that wrote it (the script says)
};

/// `s` as a gnuplot double-quoted string literal (quotes and backslashes escaped).
std::string gnuplot_string(const std::string& s);
/// `s` as literal text in the enhanced text mode the figures use (which reads `a_1` as a
/// subscript): each of _ ^ @ & ~ { } escaped. For names (joints) in titles and labels.
std::string gnuplot_literal(const std::string& s);

/// The gnuplot script of `figure` (it starts with `reset`, so several can run in one process).
std::string gnuplot_script(const Figure& figure);

/// The full path of `program` if it can be executed (a bare name is looked up on PATH), else "".
using io::find_program;

/// gnuplot is not on PATH (or cannot be started).
class GnuplotMissing : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Runs `program` (default: gnuplot from PATH) on the scripts in folder `dir` with `dir` as the
/// working folder. Throws GnuplotMissing when it cannot be started, std::runtime_error (with
/// gnuplot's messages) when it fails.
void run_gnuplot(const std::filesystem::path& dir, const std::vector<std::string>& scripts,
                 const std::string& program = "gnuplot");

/// Draws one figure as the PNG file `png`, whole or not at all: `make` writes the figure's data
/// into a fresh folder beside `png` (`.FILE.tmp-PID`) and returns the Figure, whose script is
/// written there and run with `program` (run_gnuplot); its PNG is renamed to `png`, and the
/// folder is removed, on failure too (the exception propagates; std::runtime_error `cannot write
/// 'PNG': REASON` where the folder cannot be made or the PNG not renamed into place).
void draw_png(const std::filesystem::path& png,
              const std::function<Figure(const std::filesystem::path& dir)>& make,
              const std::string& program = "gnuplot");

}  // namespace underact::report
