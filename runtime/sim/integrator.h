// The classical fourth-order Runge–Kutta step, on a preallocated workspace.
#pragma once

#include <Eigen/Core>

namespace underact::sim {

class Rk4 {
 public:
  explicit Rk4(int dim) : k1_(dim), k2_(dim), k3_(dim), k4_(dim), y_(dim) {}

  /// Advances y(t) to y(t + h) for y' = f(t, y); f(t, y, dy) writes dy. Allocates nothing.
  template <typename F>
  void step(F&& f, double t, Eigen::VectorXd& y, double h) noexcept {
    const Eigen::Index m = y.size();
    const double* y0 = y.data();
    double* ys = y_.data();
    f(t, y, k1_);
    for (Eigen::Index i = 0; i < m; ++i) ys[i] = y0[i] + 0.5 * h * k1_[i];
    f(t + 0.5 * h, y_, k2_);
    for (Eigen::Index i = 0; i < m; ++i) ys[i] = y0[i] + 0.5 * h * k2_[i];
    f(t + 0.5 * h, y_, k3_);
    for (Eigen::Index i = 0; i < m; ++i) ys[i] = y0[i] + h * k3_[i];
    f(t + h, y_, k4_);
    const double w = h / 6.0;
    for (Eigen::Index i = 0; i < m; ++i)
      y[i] += w * (k1_[i] + 2.0 * k2_[i] + 2.0 * k3_[i] + k4_[i]);
  }

 private:
  Eigen::VectorXd k1_, k2_, k3_, k4_, y_;
};

}  // namespace underact::sim
