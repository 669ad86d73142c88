// Random arms and states for property tests (deterministic: a fixed seed per test).
#pragma once

#include <Eigen/Core>
#include <random>

#include "runtime/model/params.h"

namespace underact::testing {

class RandomArm {
 public:
  explicit RandomArm(unsigned seed) : rng_(seed) {}

  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }

  /// Plausible link parameters: 0.1–3 kg, 0.001–0.1 kg·m², 0.1–1 m, COM anywhere on the link;
  /// gravity of random direction and magnitude up to 10 m/s².
  Params params(int n) {
    Params p;
    p.mass.resize(n);
    p.inertia.resize(n);
    p.length.resize(n);
    p.com.resize(n);
    for (int i = 0; i < n; ++i) {
      p.mass[i] = uniform(0.1, 3.0);
      p.inertia[i] = uniform(0.001, 0.1);
      p.length[i] = uniform(0.1, 1.0);
      p.com[i] = uniform(0.0, p.length[i]);
    }
    const double a = uniform(-M_PI, M_PI), g = uniform(0.0, 10.0);
    p.gravity = {g * std::cos(a), g * std::sin(a)};
    return p;
  }

  Eigen::VectorXd vector(int n, double bound) {
    Eigen::VectorXd v(n);
    for (int i = 0; i < n; ++i) v[i] = uniform(-bound, bound);
    return v;
  }
  Eigen::VectorXd angles(int n) { return vector(n, M_PI); }
  Eigen::VectorXd velocities(int n) { return vector(n, 3.0); }

 private:
  std::mt19937_64 rng_;
};

}  // namespace underact::testing
