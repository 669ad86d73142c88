#include "runtime/sim/gain_matching.h"

#include <cmath>
#include <stdexcept>

#include "runtime/sim/simulation.h"

namespace underact::sim {

GainMatch match_peak_torque(const Scenario& pid, double target, double rel_tol) {
  if (!pid.controller.pid_law()) throw std::invalid_argument("match_peak_torque: not a PID scenario");
  GainMatch m;
  auto peak = [&](double lambda) {
    Simulation sim(pid, PidTuning{lambda});
    sim.run();
    ++m.runs;
    return sim.summary().peak_torque();
  };
  auto done = [&](double f) { return std::abs(f - target) <= rel_tol * target; };
  double lo = pid.controller.gain_scale, hi = pid.controller.gain_scale;
  double f_lo = peak(lo), f_hi = f_lo;
  // Bracket: peak(lo) <= target <= peak(hi).
  for (int k = 0; k < 40 && f_hi < target; ++k) {
    lo = hi, f_lo = f_hi;
    hi *= 2.0;
    f_hi = peak(hi);
  }
  for (int k = 0; k < 40 && f_lo > target; ++k) {
    hi = lo, f_hi = f_lo;
    lo *= 0.5;
    f_lo = peak(lo);
  }
  if (done(f_lo)) return {lo, f_lo, m.runs, true};
  if (done(f_hi)) return {hi, f_hi, m.runs, true};
  if (!(f_lo <= target && target <= f_hi)) return {hi, f_hi, m.runs, false};
  for (int k = 0; k < 60; ++k) {
    const double mid = std::sqrt(lo * hi);
    const double f = peak(mid);
    if (done(f)) return {mid, f, m.runs, true};
    if (f < target) lo = mid;
    else hi = mid;
  }
  const double mid = std::sqrt(lo * hi);
  return {mid, peak(mid), m.runs, false};
}

}  // namespace underact::sim
