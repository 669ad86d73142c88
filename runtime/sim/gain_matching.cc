#include "runtime/sim/gain_matching.h"

#include <cmath>
#include <stdexcept>

#include "runtime/sim/simulation.h"

namespace underact::sim {

Scenario saturated_at(const Scenario& pid, double target) {
  Scenario sc = pid;
  sc.torque_limit = sc.torque_limit.cwiseMin(target);
  return sc;
}

GainMatch match_peak_torque(const Scenario& pid, double target, double rel_tol) {
  if (!pid.controller.pid_law()) throw std::invalid_argument("match_peak_torque: not a PID scenario");
  GainMatch m;
  auto peak = [&](double lambda) {
    Simulation sim(pid, PidTuning{lambda});
    sim.run();
    ++m.runs;
    return sim.summary().peak_torque();
  };
  const double reach = (1.0 - rel_tol) * target;
  double lo = pid.controller.gain_scale, hi = lo;
  double f_lo = peak(lo), f_hi = f_lo;
  // Bracket: peak(lo) < reach <= peak(hi).
  for (int k = 0; k < 40 && f_hi < reach; ++k) {
    lo = hi, f_lo = f_hi;
    hi *= 2.0;
    f_hi = peak(hi);
  }
  for (int k = 0; k < 40 && f_lo >= reach; ++k) {
    hi = lo, f_hi = f_lo;
    lo *= 0.5;
    f_lo = peak(lo);
  }
  if (!(f_lo < reach && reach <= f_hi)) return {hi, f_hi, m.runs, false};
  while (hi / lo > 1.0 + 1e-4) {
    const double mid = std::sqrt(lo * hi);
    const double f = peak(mid);
    if (f < reach) lo = mid, f_lo = f;
    else hi = mid, f_hi = f;
  }
  return {hi, f_hi, m.runs, std::abs(f_hi - target) <= rel_tol * target};
}

}  // namespace underact::sim
