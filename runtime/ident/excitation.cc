#include "runtime/ident/excitation.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include "runtime/control/references.h"
#include "runtime/control/trajectory_controller.h"
#include "runtime/ident/identification.h"

namespace underact::ident {

namespace {

constexpr double kFrictionSmoothing = 0.01;  // rad/s: the plant's default (runtime/sim/friction.h)
constexpr double kWorstCondition = 1e12;     // a rank-deficient run's condition number

void check_options(const model::ArmModel& model, const ExcitationOptions& o) {
  const int n = model.dof(), r = model.partition().r(), p = model.partition().p();
  if (o.harmonics < 1 || o.harmonics > control::Reference::kMaxHarmonics)
    throw std::invalid_argument("excitation: 1 to 16 harmonics");
  if (!(o.base_hz > 0) || !std::isfinite(o.base_hz))
    throw std::invalid_argument("excitation: the base frequency must be positive");
  if (!(o.duration > 0) || !std::isfinite(o.duration) || !(o.step > 0) ||
      o.duration / o.step > 1e7 || o.sample_every < 1 || o.restarts < 1 || o.iterations < 0)
    throw std::invalid_argument("excitation: bad duration, step, sampling, restarts or iterations");
  if (o.offset.size() != r || o.passive_initial.size() != p || o.lower.size() != n ||
      o.upper.size() != n || o.speed.size() != n || o.torque.size() != r || o.viscous.size() != n ||
      o.coulomb.size() != n)
    throw std::invalid_argument("excitation: option vectors of the wrong sizes");
}

// The runs of one arm and one set of options: its base parameters found once, its scratch
// sized once.
class ExcitationRun {
 public:
  ExcitationRun(model::ArmModel& model, const ExcitationOptions& o)
      : model_(model), o_(o), part_(model.partition()), base_(model_base_parameters(model)) {
    const int n = part_.n, r = part_.r(), p = part_.p();
    M_ = Eigen::MatrixXd::Zero(n, n);
    Mpp_ = Eigen::MatrixXd::Zero(p, p);
    b_ = q_ = qd_ = qdd_ = Eigen::VectorXd::Zero(n);
    qa_dd_ = tau_ = Eigen::VectorXd::Zero(r);
    qp_dd_ = Eigen::VectorXd::Zero(p);
    Y_ = Eigen::MatrixXd::Zero(n, model.regressor_columns());
    const long steps = std::lround(o.duration / o.step);
    samples_ = static_cast<int>(steps / o.sample_every) + 1;
    W_ = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(samples_) * n,
                               static_cast<Eigen::Index>(base_.base.size()));
  }

  Excitation run(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
    const int n = part_.n, r = part_.r(), p = part_.p(), K = o_.harmonics;
    refs_.clear();
    for (int k = 0; k < r; ++k) {
      double ca[control::Reference::kMaxHarmonics], cb[control::Reference::kMaxHarmonics];
      for (int h = 0; h < K; ++h) ca[h] = a(k, h), cb[h] = b(k, h);
      refs_.push_back(control::Reference::fourier(o_.offset[k], o_.base_hz, ca, cb, K));
    }
    Excitation e;
    e.a = a;
    e.b = b;
    e.offset = o_.offset;
    e.q0 = e.qd0 = Eigen::VectorXd::Zero(n);
    set_actuated(0.0, e.q0, e.qd0);
    for (int i = 0; i < p; ++i) e.q0[part_.passive[i]] = o_.passive_initial[i];
    e.peak_speed = Eigen::VectorXd::Zero(n);
    e.peak_torque = Eigen::VectorXd::Zero(r);
    e.min_q = e.max_q = e.q0;
    // The passive state y = (q_p, qd_p), RK4 (the actuated joints exactly on their series).
    Eigen::VectorXd y(2 * p), k1(2 * p), k2(2 * p), k3(2 * p), k4(2 * p), tmp(2 * p);
    for (int i = 0; i < p; ++i) y[i] = o_.passive_initial[i], y[p + i] = 0.0;
    const long steps = std::lround(o_.duration / o_.step);
    const double h = o_.step;
    int sample = 0;
    for (long s = 0; s <= steps; ++s) {
      const double t = s * h;
      derivative(t, y, k1);  // also leaves q_, qd_, tau_ at (t, y)
      observe(e);
      if (s % o_.sample_every == 0 && sample < samples_) {
        model_.regressor(q_, qd_, qdd_, Y_);
        for (int i = 0; i < n; ++i)
          for (std::size_t j = 0; j < base_.base.size(); ++j)
            W_(static_cast<Eigen::Index>(sample) * n + i, static_cast<Eigen::Index>(j)) =
                Y_(i, base_.base[j]);
        ++sample;
      }
      if (s == steps) break;
      tmp = y + 0.5 * h * k1;
      derivative(t + 0.5 * h, tmp, k2);
      tmp = y + 0.5 * h * k2;
      derivative(t + 0.5 * h, tmp, k3);
      tmp = y + h * k3;
      derivative(t + h, tmp, k4);
      y += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
      if (!y.allFinite()) {
        e.violation = std::numeric_limits<double>::infinity();
        break;
      }
    }
    // The condition number of the stacked base regressor (2-norm), Swevers et al. 1997's
    // criterion: the square root of its Gram matrix's (the singular values squared; below
    // 1e-8 relative their square loses digits, such runs are capped anyway).
    const auto rows = static_cast<Eigen::Index>(sample) * n;
    gram_.noalias() = W_.topRows(rows).transpose() * W_.topRows(rows);
    eigen_.compute(gram_, Eigen::EigenvaluesOnly);
    const Eigen::VectorXd& ev = eigen_.eigenvalues();  // ascending
    const double hi = ev[ev.size() - 1], lo = ev[0];
    e.condition = lo > 0 && std::isfinite(hi) ? std::min(std::sqrt(hi / lo), kWorstCondition)
                                              : kWorstCondition;
    if (!e.peak_speed.allFinite() || !e.peak_torque.allFinite())
      e.violation = std::numeric_limits<double>::infinity();
    ++evaluations_;
    e.evaluations = evaluations_;
    return e;
  }

  int evaluations() const { return evaluations_; }

 private:
  // q_a, qd_a and the required qa_dd of the series at t.
  void set_actuated(double t, Eigen::VectorXd& q, Eigen::VectorXd& qd) {
    for (int k = 0; k < part_.r(); ++k) {
      const control::ReferenceSample d = refs_[k].evaluate(t);
      q[part_.actuated[k]] = d.value;
      qd[part_.actuated[k]] = d.rate;
      qa_dd_[k] = d.acceleration;
    }
  }

  // d/dt (q_p, qd_p) at t: the passive rows of eq. (2) with tau_p = 0, the model's friction in
  // b; tau_a from the actuated rows (with their friction).
  void derivative(double t, const Eigen::VectorXd& y, Eigen::VectorXd& dy) {
    const int p = part_.p();
    set_actuated(t, q_, qd_);
    for (int i = 0; i < p; ++i) q_[part_.passive[i]] = y[i], qd_[part_.passive[i]] = y[p + i];
    model_.dynamics(q_, qd_, M_, b_);
    for (int i = 0; i < part_.n; ++i)
      b_[i] += o_.viscous[i] * qd_[i] + o_.coulomb[i] * std::tanh(qd_[i] / kFrictionSmoothing);
    if (control::collocated_torque(part_, M_, b_, qa_dd_, Mpp_, qp_dd_, tau_) != 0) {
      dy.setConstant(std::numeric_limits<double>::quiet_NaN());
      return;
    }
    for (int k = 0; k < part_.r(); ++k) qdd_[part_.actuated[k]] = qa_dd_[k];
    for (int i = 0; i < p; ++i) {
      qdd_[part_.passive[i]] = qp_dd_[i];
      dy[i] = y[p + i];
      dy[p + i] = qp_dd_[i];
    }
  }

  // A relative excess v over joint i's limit of that kind: kept where it is the largest.
  static void note(Excitation& e, double v, int i, Excitation::Limit kind) {
    if (!(v > e.violation)) return;
    e.violation = v;
    e.violated_joint = i;
    e.violated = kind;
  }

  // The peaks and the limits' relative excess at the state derivative() left.
  void observe(Excitation& e) const {
    const int n = part_.n, r = part_.r();
    for (int i = 0; i < n; ++i) {
      e.peak_speed[i] = std::max(e.peak_speed[i], std::abs(qd_[i]));
      e.min_q[i] = std::min(e.min_q[i], q_[i]);
      e.max_q[i] = std::max(e.max_q[i], q_[i]);
      const double span =
          std::isfinite(o_.upper[i] - o_.lower[i]) ? o_.upper[i] - o_.lower[i] : 1.0;
      note(e, std::abs(qd_[i]) / o_.speed[i] - 1.0, i, Excitation::Limit::speed);
      note(e, std::max((q_[i] - o_.upper[i]) / span, (o_.lower[i] - q_[i]) / span), i,
           Excitation::Limit::position);
    }
    for (int k = 0; k < r; ++k) {
      e.peak_torque[k] = std::max(e.peak_torque[k], std::abs(tau_[k]));
      note(e, std::abs(tau_[k]) / o_.torque[k] - 1.0, part_.actuated[k], Excitation::Limit::torque);
    }
    if (!(e.violation >= 0))
      e.violation = e.violation < 0 ? 0.0 : std::numeric_limits<double>::infinity();
  }

  model::ArmModel& model_;
  const ExcitationOptions& o_;
  const model::Partition& part_;
  coupling::BaseParameters base_;
  std::vector<control::Reference> refs_;
  Eigen::MatrixXd M_, Mpp_, Y_, W_, gram_;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen_;
  Eigen::VectorXd b_, q_, qd_, qdd_, qa_dd_, tau_, qp_dd_;
  int samples_ = 0, evaluations_ = 0;
};

// What Nelder-Mead minimises: log of the condition number, plus a penalty growing with the
// limits' excess (any excess costs more than every feasible run).
double excitation_cost(const Excitation& e) {
  const double c = std::log(e.condition);
  if (e.violation <= 0) return c;
  if (!std::isfinite(e.violation)) return 1e6;
  return std::log(kWorstCondition) + 1.0 + 100.0 * e.violation;
}

// A uniform double in [-1, 1) from the generator's bits (the same on every platform).
double uniform_signed(std::mt19937_64& g) {
  return 2.0 * static_cast<double>(g() >> 11) * 0x1.0p-53 - 1.0;
}

}  // namespace

Excitation evaluate_excitation(model::ArmModel& model, const Eigen::MatrixXd& a,
                               const Eigen::MatrixXd& b, const ExcitationOptions& options) {
  check_options(model, options);
  ExcitationRun run(model, options);
  return run.run(a, b);
}

Excitation optimise_excitation(model::ArmModel& model, const ExcitationOptions& o) {
  check_options(model, o);
  const int r = model.partition().r(), K = o.harmonics, d = 2 * r * K;
  ExcitationRun run(model, o);
  const auto unpack = [&](const Eigen::VectorXd& x, Eigen::MatrixXd& a, Eigen::MatrixXd& b) {
    a.resize(r, K);
    b.resize(r, K);
    for (int k = 0; k < r; ++k)
      for (int h = 0; h < K; ++h) a(k, h) = x[2 * (k * K + h)], b(k, h) = x[2 * (k * K + h) + 1];
  };
  Eigen::MatrixXd a, b;
  const auto evaluate = [&](const Eigen::VectorXd& x, Excitation& out) {
    unpack(x, a, b);
    out = run.run(a, b);
    return excitation_cost(out);
  };
  std::mt19937_64 gen(o.seed);
  Excitation best;
  double best_cost = std::numeric_limits<double>::infinity();
  for (int start = 0; start < o.restarts; ++start) {
    // A random start well within the speed limits: each joint's rate is at most
    // sum_k |a_k| + |b_k| (Swevers et al. 1997's series), here half its limit.
    Eigen::VectorXd x0(d);
    for (int k = 0; k < r; ++k) {
      const double vmax = o.speed[model.partition().actuated[k]];
      double sum = 0;
      for (int h = 0; h < 2 * K; ++h) sum += std::abs(x0[2 * k * K + h] = uniform_signed(gen));
      for (int h = 0; h < 2 * K; ++h) x0[2 * k * K + h] *= 0.5 * vmax / sum;
    }
    // Nelder-Mead: the simplex x0 and x0 + 10 % of the speed limit along each axis; reflection
    // 1, expansion 2, contraction 1/2, shrink 1/2.
    std::vector<Eigen::VectorXd> x(d + 1, x0);
    std::vector<double> f(d + 1);
    std::vector<Excitation> runs(d + 1);
    for (int i = 0; i < d; ++i)
      x[i + 1][i] += 0.1 * o.speed[model.partition().actuated[i / (2 * K)]];
    for (int i = 0; i <= d; ++i) f[i] = evaluate(x[i], runs[i]);
    std::vector<int> order(d + 1);
    Excitation trial;
    for (int it = 0; it < o.iterations; ++it) {
      for (int i = 0; i <= d; ++i) order[i] = i;
      std::sort(order.begin(), order.end(), [&](int i, int j) { return f[i] < f[j]; });
      const int lo = order[0], hi = order[d], second = order[d - 1];
      Eigen::VectorXd centre = Eigen::VectorXd::Zero(d);
      for (int i = 0; i <= d; ++i)
        if (i != hi) centre += x[i];
      centre /= d;
      const Eigen::VectorXd xr = centre + (centre - x[hi]);
      const double fr = evaluate(xr, trial);
      if (fr < f[lo]) {
        Excitation expanded;
        const Eigen::VectorXd xe = centre + 2.0 * (centre - x[hi]);
        const double fe = evaluate(xe, expanded);
        if (fe < fr)
          x[hi] = xe, f[hi] = fe, runs[hi] = expanded;
        else
          x[hi] = xr, f[hi] = fr, runs[hi] = trial;
        continue;
      }
      if (fr < f[second]) {
        x[hi] = xr, f[hi] = fr, runs[hi] = trial;
        continue;
      }
      const Eigen::VectorXd xc = fr < f[hi] ? Eigen::VectorXd(centre + 0.5 * (xr - centre))
                                            : Eigen::VectorXd(centre + 0.5 * (x[hi] - centre));
      const double fc = evaluate(xc, trial);
      if (fc < std::min(fr, f[hi])) {
        x[hi] = xc, f[hi] = fc, runs[hi] = trial;
        continue;
      }
      for (int i = 0; i <= d; ++i) {  // shrink towards the best
        if (i == lo) continue;
        x[i] = x[lo] + 0.5 * (x[i] - x[lo]);
        f[i] = evaluate(x[i], runs[i]);
      }
    }
    for (int i = 0; i <= d; ++i)
      if (f[i] < best_cost) best_cost = f[i], best = runs[i];
  }
  best.evaluations = run.evaluations();
  return best;
}

}  // namespace underact::ident
