#include "runtime/sim/plant.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "runtime/model/small_solve.h"

namespace underact::sim {

void check_plant_config(const PlantConfig& c, int n, int r) {
  if (static_cast<int>(c.friction.joints.size()) != n)
    throw std::invalid_argument("Plant: one friction entry per joint is needed");
  if (!(c.friction.smoothing > 0.0))
    throw std::invalid_argument("Plant: the friction smoothing velocity must be positive");
  for (const JointFriction& f : c.friction.joints)
    if (!(f.stribeck > 0.0))
      throw std::invalid_argument("Plant: the Stribeck velocity must be positive");
  if (c.torque_limit.size() != r)
    throw std::invalid_argument("Plant: one torque limit per actuated joint is needed");
  if (c.disturbance.constant.size() != n || c.disturbance.sine_amplitude.size() != n)
    throw std::invalid_argument("Plant: disturbances need one value per joint");
  if (c.substeps < 1) throw std::invalid_argument("Plant: substeps must be at least 1");
}

Plant::Plant(std::unique_ptr<model::ArmModel> truth, PlantConfig config)
    : truth_(std::move(truth)),
      config_(std::move(config)),
      rk4_(2 * truth_->dof()),
      y_(Eigen::VectorXd::Zero(2 * truth_->dof())),
      braked_(truth_->partition().p(), 0),
      held_(truth_->dof(), 0),
      tau_a_(Eigen::VectorXd::Zero(truth_->partition().r())),
      holding_(Eigen::VectorXd::Zero(truth_->partition().p())),
      M_(truth_->dof(), truth_->dof()),
      A_(truth_->dof(), truth_->dof()),
      B_(truth_->dof(), 1),
      b_(truth_->dof()),
      tau_(truth_->dof()),
      dist_(truth_->dof()),
      qdd_r_(truth_->partition().r()),
      hold_(truth_->partition().p()),
      free_(truth_->dof()) {
  check_plant_config(config_, dof(), truth_->partition().r());
  has_disturbance_ = !config_.disturbance.is_zero();
  update_held();
}

void Plant::reset(double t, const Eigen::Ref<const Eigen::VectorXd>& q,
                  const Eigen::Ref<const Eigen::VectorXd>& qd) {
  if (q.size() != dof() || qd.size() != dof())
    throw std::invalid_argument("Plant::reset: q and qd need n values");
  t_ = t;
  y_.head(dof()) = q;
  y_.tail(dof()) = qd;
  std::fill(braked_.begin(), braked_.end(), 0);
  tau_a_.setZero();
  holding_.setZero();
  update_held();
}

void Plant::update_held() noexcept {
  const model::Partition& part = truth_->partition();
  std::fill(held_.begin(), held_.end(), 0);
  for (int k = 0; k < part.p(); ++k) held_[part.passive[k]] = braked_[k];
  free_count_ = 0;
  for (int i = 0; i < dof(); ++i)
    if (!held_[i]) free_[free_count_++] = i;
}

void Plant::set_brakes(const std::vector<char>& engage) noexcept {
  const model::Partition& part = truth_->partition();
  const int n = dof();
  for (int k = 0; k < part.p(); ++k) {
    if (engage[k] == braked_[k]) continue;
    const int j = part.passive[k];
    if (engage[k]) {
      // Impulse lambda at joint j on the joints free until now: M_FF dqd_F = e_j lambda with
      // dqd_j = -qd_j (a perfectly inelastic stop of joint j).
      truth_->mass_matrix(y_.head(n), M_);
      int kj = 0;
      for (int a = 0; a < free_count_; ++a) {
        if (free_[a] == j) kj = a;
        for (int c = 0; c < free_count_; ++c) A_(a, c) = M_(free_[a], free_[c]);
        B_(a, 0) = 0.0;
      }
      B_(kj, 0) = 1.0;
      Eigen::Block<Eigen::MatrixXd> A = A_.topLeftCorner(free_count_, free_count_);
      Eigen::Block<Eigen::MatrixXd> x = B_.topRows(free_count_);
      if (model::cholesky_solve_in_place(A, x)) {
        const double lambda = -y_[n + j] / x(kj, 0);
        for (int a = 0; a < free_count_; ++a) y_[n + free_[a]] += lambda * x(a, 0);
      }
      y_[n + j] = 0.0;
    }
    braked_[k] = engage[k];
    update_held();
  }
}

void Plant::acceleration(double t, const Eigen::Ref<const Eigen::VectorXd>& q,
                         const Eigen::Ref<const Eigen::VectorXd>& qd,
                         Eigen::Ref<Eigen::VectorXd> qdd) noexcept {
  const model::Partition& part = truth_->partition();
  const int n = dof();
  // Generalised force besides the brakes: tau (tau_p = 0, eq. (2)) - f + d.
  double* force = tau_.data();
  if (has_disturbance_) {
    config_.disturbance.torque(t, dist_);
    for (int i = 0; i < n; ++i) force[i] = dist_[i] - config_.friction.torque(i, qd[i]);
  } else {
    for (int i = 0; i < n; ++i) force[i] = -config_.friction.torque(i, qd[i]);
  }
  const int* act = part.actuated.data();
  for (int k = 0; k < part.r(); ++k) force[act[k]] += tau_a_[k];
  if (free_count_ == n) {  // no brake engaged: the generated forward dynamics, eq. (1)
    truth_->forward_dynamics(q, qd, tau_, qdd);
    if (record_holding_) holding_.setZero();
    record_holding_ = false;
    return;
  }
  if (free_count_ == part.r()) {  // every passive joint braked: eq. (21) and the holding torque
    truth_->braked_forward_dynamics(q, qd, tau_, qdd_r_, hold_);
    for (int i = 0; i < n; ++i) qdd[i] = 0.0;
    for (int k = 0; k < part.r(); ++k) qdd[part.actuated[k]] = qdd_r_[k];
    if (record_holding_) holding_ = hold_;
    record_holding_ = false;
    return;
  }
  truth_->dynamics(q, qd, M_, b_);  // M and b of eq. (1)
  // Reduced dynamics of the free joints: M_FF qdd_F = (tau - b)_F, qdd of held joints = 0.
  const int m = free_count_;
  for (int a = 0; a < m; ++a) {
    const int i = free_[a];
    for (int c = 0; c <= a; ++c) A_(a, c) = M_(i, free_[c]);  // the lower triangle is read
    B_(a, 0) = tau_[i] - b_[i];
  }
  for (int i = 0; i < n; ++i) qdd[i] = 0.0;
  if (m == 1) {  // one free joint (a braked two-link arm): a division
    qdd[free_[0]] = B_(0, 0) / A_(0, 0);
  } else {
    Eigen::Block<Eigen::MatrixXd> A = A_.topLeftCorner(m, m);
    Eigen::Block<Eigen::MatrixXd> x = B_.topRows(m);
    if (model::cholesky_solve_in_place(A, x))  // M_FF is positive definite: never fails
      for (int a = 0; a < m; ++a) qdd[free_[a]] = x(a, 0);
  }
  if (record_holding_) {
    record_holding_ = false;
    for (int k = 0; k < part.p(); ++k) {
      const int j = part.passive[k];
      holding_[k] = braked_[k] ? M_.row(j).transpose().dot(qdd) + b_[j] - tau_[j] : 0.0;
    }
  }
}

void Plant::step(const Eigen::Ref<const Eigen::VectorXd>& tau_a, double period) noexcept {
  const int n = dof();
  for (int k = 0; k < tau_a_.size(); ++k) {
    const double lim = config_.torque_limit[k];
    const double cmd = std::isfinite(tau_a[k]) ? tau_a[k] : 0.0;
    tau_a_[k] = cmd > lim ? lim : (cmd < -lim ? -lim : cmd);  // actuator saturation
  }
  record_holding_ = true;
  const double h = period / config_.substeps;
  auto f = [&](double t, const Eigen::VectorXd& y, Eigen::VectorXd& dy) {
    for (int i = 0; i < n; ++i) dy[i] = held_[i] ? 0.0 : y[n + i];
    acceleration(t, y.head(n), y.tail(n), dy.tail(n));
  };
  const double t0 = t_;
  for (int s = 0; s < config_.substeps; ++s) rk4_.step(f, t0 + s * h, y_, h);
  t_ = t0 + period;
  for (int i = 0; i < n; ++i)
    if (held_[i]) y_[n + i] = 0.0;
}

}  // namespace underact::sim
