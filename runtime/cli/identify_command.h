// `underact identify --robot SPEC --log RUN.csv [--log ...] [--validate RUN2.csv] [--cutoff HZ]
// [--min-speed V] [--backend numeric|generated] [--gravity G] [--out ARM-identified.yaml]
// [--figure FILE.png [--truth ROBOT]]` (docs/cli.md): the arm's base parameters identified from
// its logs (runtime/ident/identification.h): the condition number of the regressor, each base
// parameter with its standard deviation beside the spec's value, and the validation log's
// relative torque error, as text on stdout; with --out, the spec with a full, physically
// consistent parameter set that reproduces them; with --figure, the torques predicted against
// the logged and the parameters against the truth's or the spec's, drawn with gnuplot
// (runtime/report/identification_figure.h).
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace underact::cli {

struct IdentifyOptions {
  std::string robot;              ///< the robot spec (YAML, URDF or overlay)
  std::vector<std::string> logs;  ///< trajectory.csv of underact simulate, or underact uarm's log
  std::string validate;           ///< a log to validate on, or empty
  double cutoff_hz = 20.0;        ///< the zero-phase filter's cutoff; 0: none
  double min_speed = 0.05;        ///< rows of joints slower than this are dropped (rad/s, m/s)
  std::string backend;            ///< "numeric", "generated", or empty: generated where it has Y
  /// The gravity the logs ran under (a log records none), m/s² in the base frame: two values
  /// for a planar arm, three for a spatial one; empty: the spec's.
  std::vector<double> gravity;
  /// The identified robot spec to write (a YAML spec's copy with a full, physically consistent
  /// parameter set: runtime/ident/consistent_parameters.h; for a URDF robot an overlay of its
  /// URDF with that set and the friction under `joints:`), or empty.
  std::string out;
  /// The figure to draw (a .png; gnuplot): the torques on the validation log (else the first
  /// log), logged and predicted, and the base parameters against the reference; or empty.
  std::string figure;
  /// The reference of the figure's parameters: a robot description of the same joints whose
  /// base parameters are the truth (a simulated plant's); empty: the spec's, labelled "spec".
  std::string truth;
};

/// Runs the command; throws description::SpecError or UsageError on bad input (a bad log:
/// UsageError naming the file, the line and the column, or the parameters not excited; a bad
/// --figure or --truth: UsageError naming the option and the value); report::GnuplotMissing
/// for --figure without gnuplot, before any work.
void run_identify(const IdentifyOptions& options, std::ostream& out);

}  // namespace underact::cli
