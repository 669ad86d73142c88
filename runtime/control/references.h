// Desired trajectories of one coordinate (a joint angle q_i^d or a task coordinate x_i^d): the
// value, its rate and its acceleration at time t, as the surfaces (18) (23) and the required
// accelerations (19) (24) need them. Values are SI (rad, m); evaluation allocates nothing.
#pragma once

namespace underact::control {

/// x^d(t), xdot^d(t), xddot^d(t).
struct ReferenceSample {
  double value = 0.0;
  double rate = 0.0;
  double acceleration = 0.0;
};

/// One coordinate's reference.
///  - constant: a set-point;
///  - sine: offset + amplitude sin(2 pi t / period + phase);
///  - step: `from` before `at`, `to` from then on (rate and acceleration zero);
///  - polynomial: sum_k c_k tau^k with tau = t - start clamped to [0, duration]
///    (rate and acceleration zero outside the interval).
/// An anchored reference (offset, or step's `from`, not given) takes it from the coordinate's
/// initial value, so that x^d(0) = x(0): call anchor() once with that value.
class Reference {
 public:
  enum class Kind { constant, sine, step, polynomial };

  static Reference constant(double value);
  /// `anchored`: the offset is chosen so that the reference starts at the initial value.
  static Reference sine(double offset, double amplitude, double period, double phase,
                        bool anchored);
  static Reference step(double from, double to, double at, bool anchored);
  /// At most kMaxCoefficients coefficients (c_0 first); duration may be infinite.
  static Reference polynomial(const double* c, int count, double start, double duration);
  static constexpr int kMaxCoefficients = 8;

  Kind kind() const { return kind_; }
  bool anchored() const { return anchored_; }
  /// Resolves an anchored reference against the coordinate's initial value x(0).
  void anchor(double initial_value);

  ReferenceSample evaluate(double t) const noexcept;

 private:
  Kind kind_ = Kind::constant;
  bool anchored_ = false;
  double a_ = 0.0, b_ = 0.0, c_ = 0.0, d_ = 0.0;  // per kind, see the factories
  double coeff_[kMaxCoefficients] = {};
  int count_ = 0;
};

}  // namespace underact::control
