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
    f(t, y, k1_);
    y_ = y + (0.5 * h) * k1_;
    f(t + 0.5 * h, y_, k2_);
    y_ = y + (0.5 * h) * k2_;
    f(t + 0.5 * h, y_, k3_);
    y_ = y + h * k3_;
    f(t + h, y_, k4_);
    y += (h / 6.0) * (k1_ + 2.0 * k2_ + 2.0 * k3_ + k4_);
  }

 private:
  Eigen::VectorXd k1_, k2_, k3_, k4_, y_;
};

}  // namespace underact::sim
