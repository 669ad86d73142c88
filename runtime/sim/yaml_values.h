// Typed values of the runtime's input files (scenarios, experiments), read through
// description::Node so that every mistake names its file, line, column, key and value. The scenario
// loader (scenario.cc) and the experiment loader (rt/experiment_config.cc) share these.
#pragma once

#include <Eigen/Core>

#include "description/yaml_node.h"

namespace underact::sim {

using description::Node;

/// A checker of one number: its value, or a SpecError at the node.
using NumberCheck = double (*)(const Node&);
inline double any_number(const Node& n) { return n.as_double(); }
inline double positive(const Node& n) { return n.as_positive(); }

/// A whole number in [lo, hi].
int integer_in(const Node& n, int lo, int hi);
/// A whole number >= 1 (and at most 1e9).
int positive_int(const Node& n);

/// Exactly `size` numbers, each passing `check`, times `scale`.
Eigen::VectorXd read_vector(const Node& n, int size, double scale = 1.0,
                            NumberCheck check = any_number);
/// One number for all `size` values, or `size` of them; each passes `check`, times `scale`.
Eigen::VectorXd read_scalar_or_vector(const Node& n, int size, NumberCheck check,
                                      double scale = 1.0);
/// The largest |entry| of a gain matrix.
inline constexpr double kMaxGain = 1e9;
/// An r x r gain matrix: a scalar g (g I), a list of r numbers (the diagonal) or r lists of r
/// (in full). Every entry within ±kMaxGain; the diagonal positive (`zero_ok`: non-negative, for
/// the PID's K_i), the rest of any sign.
Eigen::MatrixXd read_gain(const Node& n, int r, bool zero_ok = false);

}  // namespace underact::sim
