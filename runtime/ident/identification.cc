#include "runtime/ident/identification.h"

#include <fmt/format.h>

#include <Eigen/QR>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>

#include "runtime/coupling/configuration_sampler.h"
#include "runtime/model/regressor.h"

namespace underact::ident {

namespace {

// The column `name` of the log, or -1; `required` ones throw naming what a log needs.
int log_column(const io::CsvTable& log, const std::string& name, bool required) {
  const int c = log.find(name);
  if (c < 0 && required)
    throw IdentificationError(fmt::format(
        "{}: no column '{}' (a log needs t, each joint's position under its name and tau_NAME "
        "of each actuated joint, as underact simulate's trajectory.csv and underact uarm's "
        "log have)",
        log.file, name));
  return c;
}

}  // namespace

std::vector<std::string> log_columns_read(const description::RobotSpec& spec) {
  std::vector<std::string> c{"t"};
  for (const auto& j : spec.joints) {
    c.push_back(j.name);
    c.push_back("qdot_" + j.name);
    if (j.actuated) {
      c.push_back("applied_" + j.name);
      c.push_back("tau_" + j.name);
    } else {
      c.push_back("brake_" + j.name);
    }
  }
  return c;
}

LogSamples log_samples(const io::CsvTable& log, const description::RobotSpec& spec) {
  const int n = spec.dof();
  LogSamples s;
  s.file = log.file;
  const int t_col = log_column(log, "t", true);
  std::vector<int> q_col(n), qd_col(n, -1), tau_col(n, -1), brake_col(n, -1);
  bool all_qd = true;
  bool applied = false;  // the actuators' torques (applied_), held over the period before a row
  for (int i = 0; i < n; ++i) {
    const auto& j = spec.joints[i];
    q_col[i] = log_column(log, j.name, true);
    qd_col[i] = log_column(log, "qdot_" + j.name, false);
    all_qd = all_qd && qd_col[i] >= 0;
    if (j.actuated) {
      tau_col[i] = log_column(log, "applied_" + j.name, false);
      applied = applied || tau_col[i] >= 0;
      if (tau_col[i] < 0) tau_col[i] = log_column(log, "tau_" + j.name, true);
    } else {
      brake_col[i] = log_column(log, "brake_" + j.name, false);
    }
  }
  std::size_t rows = log.rows();
  if (rows < 3)
    throw IdentificationError(fmt::format(
        "{}: {} samples; identification needs many more (a run's log)", log.file, rows));
  // One period from row to row, or a whole number of them where samples were missed (a piece
  // ends there); a final, shorter interval (a run's last row) is dropped. The period is the
  // median rise but the final one's: most rows are one period apart.
  std::vector<double> steps;
  steps.reserve(rows);
  for (std::size_t k = 1; k + 1 < rows; ++k) {
    const double step = log.at(k, t_col) - log.at(k - 1, t_col);
    if (!(step > 0))
      throw IdentificationError(fmt::format("{}:{}: column 't': {} does not rise after {}",
                                            log.file, k + 2, log.at(k, t_col),
                                            log.at(k - 1, t_col)));
    steps.push_back(step);
  }
  std::nth_element(steps.begin(), steps.begin() + static_cast<long>(steps.size() / 2), steps.end());
  const double dt = steps[steps.size() / 2];
  std::vector<std::size_t> starts{0};  // the log's rows where the pieces begin
  for (std::size_t k = 1; k < rows; ++k) {
    const double step = log.at(k, t_col) - log.at(k - 1, t_col);
    if (std::abs(step - dt) <= 1e-6 * dt) continue;
    if (k + 1 == rows && step > 0 && step < dt) {
      --rows;
      break;
    }
    const double periods = std::round(step / dt);
    if (periods >= 2 && periods < 1e9 && std::abs(step - periods * dt) <= 1e-6 * dt) {
      starts.push_back(k);
      s.missed += static_cast<std::int64_t>(periods) - 1;
      continue;
    }
    throw IdentificationError(fmt::format(
        "{}:{}: column 't': {} is not one period ({:.6g} s), nor a whole number of them (samples "
        "missed), after {}: the samples must be uniform",
        log.file, k + 2, log.at(k, t_col), dt, log.at(k - 1, t_col)));
  }
  starts.push_back(rows);
  // A row's torque is the one held over the period after it: applied_ is the next row's.
  std::vector<std::size_t> kept;  // the log's rows the samples are, piece by piece
  s.pieces.clear();
  for (std::size_t p = 0; p + 1 < starts.size(); ++p) {
    const std::size_t end = starts[p + 1] - (applied ? 1 : 0);
    if (end <= starts[p]) continue;
    s.pieces.push_back(static_cast<Eigen::Index>(kept.size()));
    for (std::size_t k = starts[p]; k < end; ++k) kept.push_back(k);
  }
  s.dt = dt;
  const Eigen::Index m = static_cast<Eigen::Index>(kept.size());
  s.t.resize(m);
  s.q.resize(m, n);
  s.tau = Eigen::MatrixXd::Zero(m, n);
  s.braked = Eigen::MatrixXd::Zero(m, n);
  if (all_qd) s.qd.resize(m, n);
  for (Eigen::Index k = 0; k < m; ++k) {
    const std::size_t row = kept[static_cast<std::size_t>(k)];
    s.t[k] = log.at(row, t_col);
    for (int i = 0; i < n; ++i) {
      s.q(k, i) = log.at(row, static_cast<std::size_t>(q_col[i]));
      if (all_qd) s.qd(k, i) = log.at(row, static_cast<std::size_t>(qd_col[i]));
      if (tau_col[i] >= 0)
        s.tau(k, i) = log.at(row + (applied ? 1 : 0), static_cast<std::size_t>(tau_col[i]));
      if (brake_col[i] >= 0)
        s.braked(k, i) = log.at(row, static_cast<std::size_t>(brake_col[i])) != 0.0;
    }
  }
  return s;
}

void zero_phase_lowpass(Eigen::Ref<Eigen::MatrixXd> x, double dt, double cutoff_hz) {
  // Second-order Butterworth by the bilinear transform, the cutoff pre-warped.
  const double K = std::tan(M_PI * cutoff_hz * dt), r2 = std::sqrt(2.0);
  const double norm = 1.0 / (1.0 + r2 * K + K * K);
  const double b0 = K * K * norm, b1 = 2.0 * b0, b2 = b0;
  const double a1 = 2.0 * (K * K - 1.0) * norm, a2 = (1.0 - r2 * K + K * K) * norm;
  const Eigen::Index m = x.rows();
  if (m == 0) return;
  for (Eigen::Index c = 0; c < x.cols(); ++c)
    for (int pass = 0; pass < 2; ++pass) {
      auto at = [&](Eigen::Index k) -> double& { return x(pass == 0 ? k : m - 1 - k, c); };
      double x1 = at(0), x2 = x1, y1 = x1, y2 = x1;  // at rest at the first sample's value
      for (Eigen::Index k = 0; k < m; ++k) {
        const double in = at(k);
        const double out = b0 * in + b1 * x1 + b2 * x2 - a1 * y1 - a2 * y2;
        x2 = x1, x1 = in, y2 = y1, y1 = out;
        at(k) = out;
      }
    }
}

namespace {

// A log filtered and differentiated for its rows, piece by piece: the samples [first, last) of
// each piece long enough for the filter's edges kept.
struct PreparedLog {
  Eigen::MatrixXd q, qd, qdd, tau;
  const LogSamples* log;
  std::vector<std::pair<Eigen::Index, Eigen::Index>> kept;  // [first, last) of each piece
  int short_samples = 0;  // the samples of the pieces too short to keep
};

// Filters (zero-phase) the positions, the logged velocities and the torques, differentiates by
// central differences (the velocities where the log has none, then the accelerations) and
// averages the torques of the two periods each acceleration spans: each piece alone.
PreparedLog prepare_log(const LogSamples& s, int n, const IdentificationOptions& options) {
  PreparedLog p;
  p.log = &s;
  const Eigen::Index m = s.q.rows();
  const bool filter = options.cutoff_hz > 0;
  if (filter && !(options.cutoff_hz < 0.5 / s.dt))
    throw IdentificationError(
        fmt::format("{}: the filter's cutoff {} Hz is not below half the sampling rate ({} Hz)",
                    s.file, options.cutoff_hz, 0.5 / s.dt));
  // The filter's start and end transients: about two periods of the cutoff at each end.
  const Eigen::Index edge =
      2 + (filter ? static_cast<Eigen::Index>(std::ceil(2.0 / (options.cutoff_hz * s.dt))) : 0);
  p.q = s.q;
  p.tau = s.tau;
  p.qd = s.qd.size() ? s.qd : Eigen::MatrixXd::Zero(m, n);
  p.qdd = Eigen::MatrixXd::Zero(m, n);
  const std::size_t pieces = s.pieces.size();
  for (std::size_t i = 0; i < pieces; ++i) {
    const Eigen::Index a = s.pieces[i], len = (i + 1 < pieces ? s.pieces[i + 1] : m) - a;
    if (len < 2 * edge + 3) {
      if (pieces == 1)
        throw IdentificationError(fmt::format(
            "{}: {} samples, fewer than the {} the filter's edges and the differences need", s.file,
            len, 2 * edge + 3));
      p.short_samples += static_cast<int>(len);
      continue;
    }
    auto q = p.q.middleRows(a, len), qd = p.qd.middleRows(a, len), qdd = p.qdd.middleRows(a, len),
         tau = p.tau.middleRows(a, len);
    if (filter) {
      zero_phase_lowpass(q, s.dt, options.cutoff_hz);
      zero_phase_lowpass(tau, s.dt, options.cutoff_hz);
    }
    auto central = [&](const auto& x, auto&& d) {
      d.middleRows(1, len - 2) = (x.bottomRows(len - 2) - x.topRows(len - 2)) / (2.0 * s.dt);
    };
    if (s.qd.size()) {
      if (filter) zero_phase_lowpass(qd, s.dt, options.cutoff_hz);
    } else {
      central(q, qd);
    }
    central(qd, qdd);
    // qdd_k is the mean acceleration over [t_(k-1), t_(k+1)], where the torques tau_(k-1) and
    // tau_k were held: their mean.
    const Eigen::MatrixXd held = tau;
    tau.bottomRows(len - 1) = 0.5 * (held.bottomRows(len - 1) + held.topRows(len - 1));
    p.kept.emplace_back(a + edge, a + len - edge);
  }
  if (p.kept.empty())
    throw IdentificationError(fmt::format(
        "{}: no piece between its missed samples has the {} samples the filter's edges and the "
        "differences need",
        s.file, 2 * edge + 3));
  return p;
}

}  // namespace

IdentificationRows identification_rows(model::ArmModel& model, const coupling::BaseParameters& base,
                                       const std::vector<LogSamples>& logs,
                                       const IdentificationOptions& options) {
  const int n = model.dof(), P = model.regressor_columns();
  const Eigen::Index b = static_cast<Eigen::Index>(base.base.size());
  std::vector<PreparedLog> prepared;
  Eigen::Index total = 0;
  IdentificationRows out;
  for (const LogSamples& s : logs) {
    prepared.push_back(prepare_log(s, n, options));
    for (const auto& [first, last] : prepared.back().kept) total += last - first;
    out.short_samples += prepared.back().short_samples;
  }
  out.W.resize(total * n, b);
  out.tau.resize(total * n);
  out.joint.reserve(static_cast<std::size_t>(total * n));
  Eigen::MatrixXd Y(n, P);
  Eigen::Index row = 0;
  const model::Partition& part = model.partition();
  for (const PreparedLog& p : prepared)
    for (const auto& [first, last] : p.kept)
      for (Eigen::Index k = first; k < last; ++k) {
        ++out.samples;
        const Eigen::VectorXd q = p.q.row(k).transpose(), qd = p.qd.row(k).transpose(),
                              qdd = p.qdd.row(k).transpose();
        model.regressor(q, qd, qdd, Y);
        for (int i = 0; i < n; ++i) {
          const bool passive =
              std::find(part.passive.begin(), part.passive.end(), i) != part.passive.end();
          // Braked over the differences' span: its torque is the brake's, unknown.
          if (passive && (p.log->braked(k - 1, i) != 0 || p.log->braked(k, i) != 0 ||
                          p.log->braked(k + 1, i) != 0)) {
            ++out.braked_rows;
            continue;
          }
          if (std::abs(qd[i]) < options.min_speed) {
            ++out.slow_rows;
            continue;
          }
          for (Eigen::Index j = 0; j < b; ++j)
            out.W(row, j) = Y(i, base.base[static_cast<std::size_t>(j)]);
          out.tau[row] = passive ? 0.0 : p.tau(k, i);
          out.joint.push_back(i);
          ++row;
        }
      }
  out.W.conservativeResize(row, b);
  out.tau.conservativeResize(row);
  if (!out.W.allFinite() || !out.tau.allFinite())
    throw IdentificationError(fmt::format(
        "{}: the samples' differences or torques overflow (values too large to identify from)",
        logs.empty() ? "the logs" : logs.front().file));
  return out;
}

TorquePrediction predicted_torques(model::ArmModel& model, const coupling::BaseParameters& base,
                                   const Eigen::VectorXd& estimate, const LogSamples& log,
                                   const IdentificationOptions& options) {
  const int n = model.dof(), P = model.regressor_columns();
  const PreparedLog p = prepare_log(log, n, options);
  Eigen::Index m = 0;
  for (const auto& [first, last] : p.kept) m += last - first;
  TorquePrediction out;
  out.t.resize(m);
  out.logged.resize(m, n);
  out.predicted.resize(m, n);
  Eigen::MatrixXd Y(n, P);
  Eigen::Index row = 0;
  for (const auto& [first, last] : p.kept)
    for (Eigen::Index k = first; k < last; ++k, ++row) {
      model.regressor(p.q.row(k).transpose(), p.qd.row(k).transpose(), p.qdd.row(k).transpose(), Y);
      out.t[row] = log.t[k];
      out.logged.row(row) = log.tau.row(k);
      for (int i = 0; i < n; ++i) {
        double tau = 0;  // Y_b pi_b: the base columns of Y
        for (std::size_t j = 0; j < base.base.size(); ++j)
          tau += Y(i, base.base[j]) * estimate[static_cast<Eigen::Index>(j)];
        out.predicted(row, i) = tau;
      }
    }
  return out;
}

coupling::BaseParameters model_base_parameters(model::ArmModel& model) {
  const int n = model.dof(), P = model.regressor_columns();
  const int states = 4 * P / n;
  std::vector<std::array<double, 2>> ranges;
  for (double r : {M_PI, 2.0, 5.0})
    for (int i = 0; i < n; ++i) ranges.push_back({-r, r});
  coupling::ConfigurationSampler sampler(ranges, coupling::kDefaultSeed);
  Eigen::VectorXd x(3 * n);
  Eigen::MatrixXd W(static_cast<Eigen::Index>(states) * n, P), Y(n, P);
  for (int s = 0; s < states; ++s) {
    sampler.next(x);
    model.regressor(x.head(n), x.segment(n, n), x.tail(n), Y);
    W.middleRows(static_cast<Eigen::Index>(s) * n, n) = Y;
  }
  return coupling::base_parameters(W, coupling::regressor_priority(n, model.partition().spatial));
}

namespace {

// The names of the base parameters' combinations, one line each of format_base_parameters.
std::vector<std::string> combination_names(const coupling::BaseParameters& b, int n, bool spatial) {
  const std::string text =
      coupling::format_base_parameters(b, model::regressor_parameter_names(n, spatial));
  std::vector<std::string> names;
  std::size_t start = 0;
  while (names.size() < b.base.size()) {
    const std::size_t end = text.find('\n', start);
    names.push_back(text.substr(start + 2, end - start - 2));
    start = end + 1;
  }
  return names;
}

// The base parameters the rows leave undetermined: the columns that pivoted QR of the
// column-scaled W does not reach within its numerical rank.
std::vector<int> unexcited(const Eigen::MatrixXd& W) {
  Eigen::VectorXd norms = W.colwise().norm();
  const double largest = norms.size() ? norms.maxCoeff() : 0.0;
  Eigen::MatrixXd scaled = W;
  for (Eigen::Index j = 0; j < W.cols(); ++j)
    scaled.col(j) /= norms[j] > 1e-12 * largest && norms[j] > 0 ? norms[j] : 1.0;
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(scaled);
  qr.setThreshold(1e-8);
  std::vector<int> out;
  for (Eigen::Index k = qr.rank(); k < W.cols(); ++k)
    out.push_back(static_cast<int>(qr.colsPermutation().indices()[k]));
  for (Eigen::Index j = 0; j < W.cols(); ++j)
    if (!(norms[j] > 1e-12 * largest) &&
        std::find(out.begin(), out.end(), static_cast<int>(j)) == out.end())
      out.push_back(static_cast<int>(j));
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

Identification identify(model::ArmModel& model, const std::vector<LogSamples>& logs,
                        const LogSamples* validation, const IdentificationOptions& options,
                        const Eigen::VectorXd& prior_viscous,
                        const Eigen::VectorXd& prior_coulomb) {
  const int n = model.dof();
  const bool spatial = model.partition().spatial;
  Identification id;
  id.base = model_base_parameters(model);
  id.names = combination_names(id.base, n, spatial);
  id.prior = id.base.of(model::parameter_vector(model.params(), prior_viscous, prior_coulomb));
  const Eigen::Index b = static_cast<Eigen::Index>(id.base.base.size());
  IdentificationRows rows = identification_rows(model, id.base, logs, options);
  id.samples = rows.samples;
  id.rows = static_cast<int>(rows.W.rows());
  id.braked_rows = rows.braked_rows;
  id.slow_rows = rows.slow_rows;
  id.short_samples = rows.short_samples;
  if (rows.W.rows() < 2 * b)
    throw IdentificationError(fmt::format(
        "{}: {} rows for {} base parameters; the logs need at least twice as many (longer runs, "
        "or joints that move faster than {} rad/s)",
        logs.empty() ? "the logs" : logs.front().file, rows.W.rows(), b, options.min_speed));
  if (const std::vector<int> missing = unexcited(rows.W); !missing.empty()) {
    std::string list;
    for (int j : missing)
      list += (list.empty() ? "" : ", ") + id.names[static_cast<std::size_t>(j)];
    throw IdentificationError(fmt::format(
        "{}: the logs do not excite every base parameter (the regressor has rank {} of {}): "
        "not determined: {}",
        logs.front().file, b - static_cast<Eigen::Index>(missing.size()), b, list));
  }
  // Ordinary least squares, then each joint's rows weighted by 1 / its residuals' deviation.
  Eigen::VectorXd x = rows.W.colPivHouseholderQr().solve(rows.tau);
  Eigen::VectorXd residual = rows.tau - rows.W * x;
  Eigen::VectorXd weight = Eigen::VectorXd::Ones(n);
  {
    Eigen::VectorXd sum = Eigen::VectorXd::Zero(n), count = Eigen::VectorXd::Zero(n);
    for (Eigen::Index r = 0; r < rows.W.rows(); ++r) {
      sum[rows.joint[static_cast<std::size_t>(r)]] += residual[r] * residual[r];
      count[rows.joint[static_cast<std::size_t>(r)]] += 1;
    }
    const double floor = 1e-12 * std::max(1.0, rows.tau.cwiseAbs().maxCoeff());
    for (int i = 0; i < n; ++i)
      if (count[i] > 0) weight[i] = 1.0 / std::max(std::sqrt(sum[i] / count[i]), floor);
  }
  for (Eigen::Index r = 0; r < rows.W.rows(); ++r) {
    const double w = weight[rows.joint[static_cast<std::size_t>(r)]];
    rows.W.row(r) *= w;
    rows.tau[r] *= w;
  }
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(rows.W);
  const Eigen::MatrixXd R = qr.matrixQR().topRows(b).triangularView<Eigen::Upper>();
  id.estimate =
      R.triangularView<Eigen::Upper>().solve((qr.householderQ().transpose() * rows.tau).head(b));
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(R);
  const Eigen::VectorXd sv = svd.singularValues();
  id.condition = sv[0] / sv[b - 1];
  residual = rows.tau - rows.W * id.estimate;
  const double sigma2 = residual.squaredNorm() / static_cast<double>(rows.W.rows() - b);
  const Eigen::MatrixXd Rinv =
      R.triangularView<Eigen::Upper>().solve(Eigen::MatrixXd::Identity(b, b));
  id.deviation = (sigma2 * (Rinv * Rinv.transpose()).diagonal()).cwiseSqrt();
  id.validation_error = std::numeric_limits<double>::quiet_NaN();
  if (validation) {
    const IdentificationRows v = identification_rows(model, id.base, {*validation}, options);
    double err = 0, ref = 0;
    const model::Partition& part = model.partition();
    for (Eigen::Index r = 0; r < v.W.rows(); ++r) {
      const int i = v.joint[static_cast<std::size_t>(r)];
      if (std::find(part.actuated.begin(), part.actuated.end(), i) == part.actuated.end()) continue;
      const double e = v.tau[r] - v.W.row(r).dot(id.estimate);
      err += e * e;
      ref += v.tau[r] * v.tau[r];
    }
    if (!(ref > 0))
      throw IdentificationError(
          fmt::format("{}: no actuated joint's torque to validate against", validation->file));
    id.validation_error = std::sqrt(err / ref);
  }
  return id;
}

description::RobotSpec spec_under_gravity(const description::RobotSpec& spec,
                                          const std::vector<double>& gravity) {
  description::RobotSpec run = spec;
  if (gravity.empty()) return run;
  const std::size_t dims = spec.spatial ? 3 : 2;
  if (gravity.size() != dims)
    throw std::invalid_argument(fmt::format("expected {} values for the {} arm '{}', got {}", dims,
                                            spec.spatial ? "spatial" : "planar", spec.name,
                                            gravity.size()));
  for (double g : gravity)
    if (!std::isfinite(g)) throw std::invalid_argument(fmt::format("{} is not a number", g));
  if (spec.spatial)
    run.gravity3 = {gravity[0], gravity[1], gravity[2]};
  else
    run.gravity = {gravity[0], gravity[1]};
  return run;
}

std::pair<Eigen::VectorXd, Eigen::VectorXd> spec_friction(const description::RobotSpec& spec) {
  const int n = spec.dof();
  Eigen::VectorXd viscous(n), coulomb(n);
  for (int i = 0; i < n; ++i) {
    viscous[i] = spec.joints[static_cast<std::size_t>(i)].friction.viscous;
    coulomb[i] = spec.joints[static_cast<std::size_t>(i)].friction.coulomb;
  }
  return {viscous, coulomb};
}

}  // namespace underact::ident
