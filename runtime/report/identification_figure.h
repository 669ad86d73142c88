// The figure of an identification (`underact identify --figure`, docs/identification.md,
// "The figure"), drawn with gnuplot (gnuplot.h): one panel per actuated joint, its torque as
// logged and as the identified base parameters predict it over a log's time; then one panel of
// the base parameters, each one's relative error against a reference (the truth, or the spec)
// in percent with a bar of ±2 standard deviations scaled alike. Plain data: the caller fills it
// (the command from runtime/ident's results).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "runtime/report/gnuplot.h"

namespace underact::report {

/// One actuated joint's torque over the log: as logged and as predicted.
struct TorqueTrace {
  std::string joint;              ///< the joint's name
  std::vector<double> logged;     ///< per time, N·m (N for a prismatic joint)
  std::vector<double> predicted;  ///< per time, the identified model's
};

/// What the identification figure shows.
struct IdentificationFigureData {
  std::string robot;                     ///< the robot's name, for the title
  std::string log;                       ///< the log the torques are of (its file name)
  std::vector<double> t;                 ///< the samples' times, s
  std::vector<TorqueTrace> torques;      ///< per actuated joint
  std::vector<std::string> names;        ///< the base parameters' names ("zz1 + 0.0676 m2")
  std::vector<double> estimate;          ///< per base parameter, SI units
  std::vector<double> deviation;         ///< per base parameter: the estimate's standard deviation
  std::vector<double> reference;         ///< per base parameter: the truth's or the spec's
  std::string reference_label = "spec";  ///< what the reference is: "truth" or "spec"
  std::string source = "underact identify";  ///< the command (the script says)
};

/// A reference this small beside the largest (in magnitude) counts as zero: its parameter has
/// no relative error, and its bar is replaced by the estimate's value and ±2 sigma as text.
inline constexpr double kZeroReference = 1e-9;

/// The identification figure `name` of `data`, its CSV files written into `dir`/data/
/// (torques.csv: t and per joint logged_J, predicted_J; parameters.csv: k, the relative error
/// and 2 sigma in percent of the reference's magnitude, NaN for a zero reference). Throws
/// std::invalid_argument when the columns' lengths disagree.
Figure identification_figure(const IdentificationFigureData& data, const std::filesystem::path& dir,
                             const std::string& name = "identification");

}  // namespace underact::report
