// The numbers of the paper's §5 that the reproduction is held against: Table 3
// (joint space), Table 4 (Cartesian space) and the statements about the PID baselines.
#pragma once

#include <array>
#include <string_view>
#include <vector>

namespace underact::report {

/// One row of Table 3.
struct PaperJointRun {
  std::string_view name;
  double delta;
  std::vector<double> initial_deg, setpoint_deg, steady_state_error_deg;
  double brake_s;
  int figure;
};

/// One row of Table 4.
struct PaperCartesianRun {
  std::string_view name;
  double delta, gamma, P, eps;
  double max_error_m;
  int figure;
};

inline const std::array<PaperJointRun, 3>& paper_table3() {
  static const std::array<PaperJointRun, 3> rows{{
      {"J1", 1.0, {-45, 90}, {90, 0}, {0.000, -0.005}, 1.39, 3},
      {"J2", 1.3, {-45, 90}, {90, 0}, {0.000, -0.053}, 1.06, 4},
      {"J3", 1.3, {0, 0, 0}, {90, 45, 45}, {0.032, 0.086, 0.080}, 1.22, 5},
  }};
  return rows;
}

inline const std::array<PaperCartesianRun, 2>& paper_table4() {
  static const std::array<PaperCartesianRun, 2> rows{{
      {"C1", 1.0, 50.0, 100.0, 0.1, 0.005, 7},
      {"C2", 1.3, 50.0, 100.0, 0.1, 0.005, 8},
  }};
  return rows;
}

/// J1's total settling time in the paper's text (§5.1): "after a total of 3.51 s".
inline constexpr double kPaperJ1SettleS = 3.51;
/// §5.2: "the maximum tracking errors for the VSC are about 5 times smaller than ... the PID".
inline constexpr double kPaperPidErrorRatio = 5.0;

}  // namespace underact::report
