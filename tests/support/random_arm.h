// Random arms and states for property tests (deterministic: a fixed seed per test).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <random>

#include "description/units.h"
#include "runtime/model/params.h"

namespace underact::testing {

class RandomArm {
 public:
  explicit RandomArm(unsigned seed) : rng_(seed) {}

  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng_);
  }
  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }

  /// Plausible link parameters: 0.1–3 kg, 0.001–0.1 kg·m², 0.1–1 m, COM anywhere on the link;
  /// gravity of random direction and magnitude up to 10 m/s². The paper's geometry (axes +1, no
  /// offsets).
  model::Params params(int n) {
    model::Params p = model::Params::sized(n);
    for (int i = 0; i < n; ++i) {
      p.mass[i] = uniform(0.1, 3.0);
      p.inertia[i] = uniform(0.001, 0.1);
      p.length[i] = uniform(0.1, 1.0);
      p.com[i] = uniform(0.0, p.length[i]);
    }
    const double a = uniform(-kPi, kPi), g = uniform(0.0, 10.0);
    p.gravity = {g * std::cos(a), g * std::sin(a)};
    return p;
  }

  /// params(n) for the spec's structure: its axis signs, and, for each kind of offset the spec
  /// has (docs/abi.md, "Parameters"), random values: zero offsets within ±180°, across offsets
  /// of the next joint and the COM within ±0.5 m. For a spec without the general geometry the
  /// same draws as params(n).
  model::Params params(const description::RobotSpec& spec) {
    if (spec.spatial) return spatial_params(spec);
    const int n = spec.dof();
    model::Params p = params(n);
    for (int i = 0; i < n; ++i) p.axis[i] = spec.joints[i].axis;
    for (int i = 0; i < n; ++i) {
      if (spec.has_zero_offsets()) p.zero_offset[i] = uniform(-kPi, kPi);
      if (spec.has_length_across()) p.length_across[i] = uniform(-0.5, 0.5);
      if (spec.has_com_across()) p.com_across[i] = uniform(-0.5, 0.5);
    }
    return p;
  }

  /// A spatial spec's parameters at random around its own: each link's mass and inertia tensor
  /// scaled by one factor in [0.5, 2] (a rigid body's tensor stays one), its COM moved by up to
  /// 0.1 m along each axis, gravity of random direction and magnitude up to 10 m/s²; the
  /// geometry (structural) kept.
  model::Params spatial_params(const description::RobotSpec& spec) {
    model::Params p = model::Params::from_spec(spec);
    for (int i = 0; i < spec.dof(); ++i) {
      const double k = uniform(0.5, 2.0);
      p.mass[i] *= k;
      p.inertia3.col(i) *= k;
      for (int c = 0; c < 3; ++c) p.com3(c, i) += uniform(-0.1, 0.1);
    }
    for (int c = 0; c < 3; ++c) p.gravity3[c] = uniform(-1.0, 1.0);
    p.gravity3 *= uniform(0.0, 10.0) / std::max(p.gravity3.norm(), 1e-9);
    return p;
  }

  /// params(n) with every quantity of the general geometry at random: axis signs, zero offsets
  /// within ±180°, across offsets within ±0.5 m.
  model::Params general_params(int n) {
    model::Params p = params(n);
    for (int i = 0; i < n; ++i) {
      p.axis[i] = integer(0, 1) ? 1.0 : -1.0;
      p.zero_offset[i] = uniform(-kPi, kPi);
      p.length_across[i] = uniform(-0.5, 0.5);
      p.com_across[i] = uniform(-0.5, 0.5);
    }
    return p;
  }

  Eigen::VectorXd vector(int n, double bound) {
    Eigen::VectorXd v(n);
    for (int i = 0; i < n; ++i) v[i] = uniform(-bound, bound);
    return v;
  }
  Eigen::VectorXd angles(int n) { return vector(n, kPi); }
  Eigen::VectorXd velocities(int n) { return vector(n, 3.0); }

 private:
  std::mt19937_64 rng_;
};

}  // namespace underact::testing
