#include "python/robot.h"

#include <fmt/format.h>
#include <pybind11/stl.h>

#include <cmath>
#include <stdexcept>

#include "python/batch.h"
#include "runtime/model/params.h"

namespace underact::python {

namespace {

using CVec = Eigen::Map<const Eigen::VectorXd>;
using Vec = Eigen::Map<Eigen::VectorXd>;
using RowMajor = Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>;

/// How a parameter is checked: the spec's rule for the key (docs/spec.md, "Limits").
struct ParamRule {
  const char* key;
  Eigen::VectorXd Params::*field;  // null: gravity
  double min, max;
  bool min_allowed;  // min itself is allowed (com may be 0, gravity -max)
};

const ParamRule kParamRules[] = {
    {"mass", &Params::mass, 0.0, description::kMaxMass, false},
    {"inertia", &Params::inertia, 0.0, description::kMaxInertia, false},
    {"length", &Params::length, 0.0, description::kMaxLength, false},
    {"com", &Params::com, 0.0, description::kMaxLength, true},
    {"gravity", nullptr, -description::kMaxGravity, description::kMaxGravity, true},
};

py::array_t<double> to_array(const Eigen::Ref<const Eigen::VectorXd>& v) {
  py::array_t<double> a(v.size());
  Vec(a.mutable_data(), v.size()) = v;
  return a;
}

void check_param(const ParamRule& rule, int i, double v) {
  const bool ok =
      std::isfinite(v) && (v > rule.min || (rule.min_allowed && v == rule.min)) && v <= rule.max;
  if (ok) return;
  const std::string what = rule.field == nullptr ? fmt::format("within ±{}", rule.max)
                           : rule.min_allowed ? fmt::format("non-negative and at most {}", rule.max)
                                              : fmt::format("positive and at most {}", rule.max);
  throw py::value_error(fmt::format("params['{}'][{}]: must be {}, got {}", rule.key, i, what, v));
}

/// The methods' shapes, in terms of the robot.
struct Dims {
  py::ssize_t n, r;
};

}  // namespace

Backend parse_backend(const py::object& backend) {
  if (backend.is_none()) return Backend::best;
  if (py::isinstance<py::str>(backend)) {
    const std::string text = backend.cast<std::string>();
    if (text == "numeric") return Backend::numeric;
    if (text == "generated") return Backend::generated;
  }
  throw py::value_error(fmt::format("backend: {} is not a backend (None, 'numeric' or 'generated')",
                                    py::repr(backend).cast<std::string>()));
}

Robot::Robot(const std::string& path, Backend backend) : spec_(description::load_robot_spec(path)) {
  try {
    model_ = make_model(spec_, Params::from_spec(spec_), backend);
  } catch (const std::invalid_argument& e) {
    throw py::value_error(fmt::format("backend='generated': {}", e.what()));
  }
  M_.resize(n(), n());
  J_.resize(3, n());
}

py::dict Robot::params() const {
  std::lock_guard<std::mutex> lock(mutex_);
  const Params& p = model_->params();
  py::dict d;
  for (const ParamRule& rule : kParamRules)
    d[rule.key] = to_array(rule.field ? p.*rule.field : Eigen::VectorXd(p.gravity));
  return d;
}

void Robot::set_params(const py::dict& values) {
  Params p = model_->params();
  for (const auto& [key, value] : values) {
    const std::string name = py::str(key).cast<std::string>();
    const ParamRule* rule = nullptr;
    for (const ParamRule& r : kParamRules)
      if (py::isinstance<py::str>(key) && name == r.key) rule = &r;
    if (!rule)
      throw py::value_error(
          fmt::format("params: unknown key {} (expected mass, inertia, length, com, gravity)",
                      py::repr(key).cast<std::string>()));
    const py::ssize_t width = rule->field ? n() : 2;
    const Array a = Array::ensure(value);
    if (!a || a.ndim() != 1 || a.shape(0) != width)
      throw py::value_error(fmt::format("params['{}']: expected {} numbers", rule->key, width));
    for (int i = 0; i < width; ++i) check_param(*rule, i, a.data()[i]);
    if (rule->field)
      p.*(rule->field) = CVec(a.data(), width);
    else
      p.gravity = CVec(a.data(), 2);
  }
  std::lock_guard<std::mutex> lock(mutex_);
  model_->set_params(p);
}

namespace {

/// Evaluates `f(in, out, k)` (f returns a status, or void) at every state of the arguments.
template <class F>
py::object evaluate(Robot& robot, const Inputs& in, std::vector<std::vector<py::ssize_t>> shapes,
                    F f) {
  constexpr bool has_status = std::is_same_v<decltype(f(in, std::declval<Outputs&>(), 0)), int>;
  Outputs out(in, std::move(shapes), has_status);
  for_each_state(in, robot.mutex(), [&](py::ssize_t k) {
    if constexpr (has_status)
      out.set_status(k, f(in, out, k));
    else
      f(in, out, k);
  });
  return out.result();
}

void bind_methods(py::class_<Robot>& c) {
  using py::arg;
  // The state arguments.
  auto q = [](Robot& r, const py::handle& h) { return std::pair{h, Arg{"q", r.n()}}; };
  auto qd = [](Robot& r, const py::handle& h) { return std::pair{h, Arg{"qd", r.n()}}; };

  c.def(
      "mass_matrix",
      [=](Robot& r, const py::object& q_) {
        const int n = r.n();
        return evaluate(r, Inputs{q(r, q_)}, {{n, n}}, [&](const Inputs& in, Outputs& out, auto k) {
          r.model().mass_matrix(CVec(in.at(0, k), n), r.M());
          RowMajor(out.at(0, k), n, n) = r.M();
        });
      },
      arg("q"), "M(q), eq. (1): (n, n), or (N, n, n) for q of shape (N, n).");
  c.def(
      "bias",
      [=](Robot& r, const py::object& q_, const py::object& qd_) {
        const int n = r.n();
        return evaluate(r, Inputs{q(r, q_), qd(r, qd_)}, {{n}},
                        [&](const Inputs& in, Outputs& out, auto k) {
                          Vec b(out.at(0, k), n);
                          r.model().bias(CVec(in.at(0, k), n), CVec(in.at(1, k), n), b);
                        });
      },
      arg("q"), arg("qd"), "b(q, qd) of eq. (1) (Coriolis, centrifugal, gravity): (n,) or (N, n).");
  c.def(
      "dynamics",
      [=](Robot& r, const py::object& q_, const py::object& qd_) {
        const int n = r.n();
        return evaluate(r, Inputs{q(r, q_), qd(r, qd_)}, {{n, n}, {n}},
                        [&](const Inputs& in, Outputs& out, auto k) {
                          Vec b(out.at(1, k), n);
                          r.model().dynamics(CVec(in.at(0, k), n), CVec(in.at(1, k), n), r.M(), b);
                          RowMajor(out.at(0, k), n, n) = r.M();
                        });
      },
      arg("q"), arg("qd"), "(M, b) of eq. (1) in one evaluation.");
  c.def(
      "forward_dynamics",
      [=](Robot& r, const py::object& q_, const py::object& qd_, const py::object& tau_) {
        const int n = r.n();
        return evaluate(r, Inputs{q(r, q_), qd(r, qd_), {tau_, Arg{"tau", n}}}, {{n}},
                        [&](const Inputs& in, Outputs& out, auto k) {
                          Vec qdd(out.at(0, k), n);
                          r.model().forward_dynamics(CVec(in.at(0, k), n), CVec(in.at(1, k), n),
                                                     CVec(in.at(2, k), n), qdd);
                        });
      },
      arg("q"), arg("qd"), arg("tau"),
      "qdd = M^-1 (tau - b), eq. (1) solved with every joint free; tau: all n joints.");
  c.def(
      "braked_forward_dynamics",
      [=](Robot& r, const py::object& q_, const py::object& qd_, const py::object& tau_) {
        const int n = r.n(), ra = r.r(), p = n - ra;
        return evaluate(r, Inputs{q(r, q_), qd(r, qd_), {tau_, Arg{"tau", n}}}, {{ra}, {p}},
                        [&](const Inputs& in, Outputs& out, auto k) {
                          Vec qa_dd(out.at(0, k), ra), hold(out.at(1, k), p);
                          r.model().braked_forward_dynamics(CVec(in.at(0, k), n),
                                                            CVec(in.at(1, k), n),
                                                            CVec(in.at(2, k), n), qa_dd, hold);
                        });
      },
      arg("q"), arg("qd"), arg("tau"),
      "Every passive joint braked: (qa_dd, hold), eq. (21) solved and the brakes' holding "
      "torques (eq. (2)).");
  c.def(
      "tip",
      [=](Robot& r, const py::object& q_) {
        const int n = r.n();
        return evaluate(r, Inputs{q(r, q_)}, {{3}}, [&](const Inputs& in, Outputs& out, auto k) {
          Vec x(out.at(0, k), 3);
          r.model().tip(CVec(in.at(0, k), n), x);
        });
      },
      arg("q"), "The tip (x, y, phi): (3,) or (N, 3).");
  c.def(
      "jacobian",
      [=](Robot& r, const py::object& q_) {
        const int n = r.n();
        return evaluate(r, Inputs{q(r, q_)}, {{3, n}}, [&](const Inputs& in, Outputs& out, auto k) {
          r.model().jacobian(CVec(in.at(0, k), n), r.J());
          RowMajor(out.at(0, k), 3, n) = r.J();
        });
      },
      arg("q"), "J(q) of eq. (7): (3, n) or (N, 3, n).");
  c.def(
      "jacobian_dot_qd",
      [=](Robot& r, const py::object& q_, const py::object& qd_) {
        const int n = r.n();
        return evaluate(r, Inputs{q(r, q_), qd(r, qd_)}, {{3}},
                        [&](const Inputs& in, Outputs& out, auto k) {
                          Vec a(out.at(0, k), 3);
                          r.model().jacobian_dot_qd(CVec(in.at(0, k), n), CVec(in.at(1, k), n), a);
                        });
      },
      arg("q"), arg("qd"), "dJ/dt qd: (3,) or (N, 3).");

  // The three torque laws share their form: accelerations of r coordinates in, (tau_a, status).
  using Law =
      int (ArmModel::*)(const VecRef&, const VecRef&, const VecRef&, Eigen::Ref<Eigen::VectorXd>);
  auto law = [&c, q, qd](const char* name, const char* acc, Law f, const char* doc) {
    c.def(
        name,
        [=](Robot& r, const py::object& q_, const py::object& qd_, const py::object& acc_) {
          const int n = r.n(), ra = r.r();
          if (f == &ArmModel::cartesian_torque && !r.partition().has_cartesian())
            throw py::value_error(
                fmt::format("cartesian_torque: robot '{}' has no Cartesian law "
                            "(n = {} > 3)",
                            r.spec().name, n));
          return evaluate(r, Inputs{q(r, q_), qd(r, qd_), {acc_, Arg{acc, ra}}}, {{ra}},
                          [&](const Inputs& in, Outputs& out, auto k) {
                            Vec tau_a(out.at(0, k), ra);
                            return (r.model().*f)(CVec(in.at(0, k), n), CVec(in.at(1, k), n),
                                                  CVec(in.at(2, k), ra), tau_a);
                          });
        },
        arg("q"), arg("qd"), arg(acc), doc);
  };
  law("joint_torque", "qc_dd", &ArmModel::joint_torque,
      "eq. (20): tau_a for the accelerations qc_dd of q_c (order of `controlled`). Returns "
      "(tau_a, status): tau_a (r,) in the order of `actuated`, status 0, or 1 where M_pd is "
      "singular (tau_a zero there); for N states (N, r) and an (N,) int32 array.");
  law("braked_torque", "qa_dd", &ArmModel::braked_torque,
      "eq. (21), every passive joint braked: tau_a for the accelerations qa_dd of the actuated "
      "joints (order of `actuated`). Returns (tau_a, status).");
  law("cartesian_torque", "xa_dd", &ArmModel::cartesian_torque,
      "eq. (12): tau_a for the accelerations xa_dd of the task coordinates x_a (order of "
      "`cartesian`). Returns (tau_a, status): status 1 where J or M_p K_p is singular. n <= 3 "
      "only.");
}

py::tuple names(const std::vector<int>& indices, const std::vector<std::string>& all) {
  py::tuple t(indices.size());
  for (std::size_t i = 0; i < indices.size(); ++i) t[i] = all[indices[i]];
  return t;
}

std::vector<std::string> joint_names(const description::RobotSpec& spec) {
  std::vector<std::string> v;
  for (const auto& j : spec.joints) v.push_back(j.name);
  return v;
}

}  // namespace

void bind_robot(py::module_& m) {
  py::class_<Robot> c(m, "Robot",
                      "One arm: its spec and its model (numeric or generated kernels). Every "
                      "method takes one state (vectors) or N states ((N, width) arrays).");
  c.def_property_readonly("name", [](const Robot& r) { return r.spec().name; });
  c.def_property_readonly("file", [](const Robot& r) { return r.spec().file; });
  c.def_property_readonly("n", &Robot::n, "Number of joints.");
  c.def_property_readonly("r", &Robot::r, "Number of actuated joints (and of tau_a).");
  c.def_property_readonly(
      "p", [](const Robot& r) { return r.partition().p(); }, "Number of passive (braked) joints.");
  c.def_property_readonly("backend", &Robot::backend, "'numeric' or 'generated'.");
  c.def_property_readonly(
      "joint_names", [](const Robot& r) { return py::tuple(py::cast(joint_names(r.spec()))); });
  c.def_property_readonly(
      "actuated",
      [](const Robot& r) { return names(r.partition().actuated, joint_names(r.spec())); },
      "q_a, eq. (2): the actuated joints' names, the order of tau_a and qa_dd.");
  c.def_property_readonly(
      "passive", [](const Robot& r) { return names(r.partition().passive, joint_names(r.spec())); },
      "q_p, eq. (2): the passive joints' names.");
  c.def_property_readonly(
      "controlled",
      [](const Robot& r) { return names(r.partition().controlled, joint_names(r.spec())); },
      "q_c, eq. (5): the joints controlled first, the order of qc_dd.");
  c.def_property_readonly(
      "cartesian",
      [](const Robot& r) {
        std::vector<std::string> xyz;
        for (int i : r.partition().cartesian) xyz.push_back(description::task_coordinate_name(i));
        return py::tuple(py::cast(xyz));
      },
      "x_a, eq. (9): the task coordinates of eq. (12), the order of xa_dd; empty if n > 3.");
  c.def_property("params", &Robot::params, &Robot::set_params,
                 "The dynamic parameters, a dict of copies: mass, inertia, length, com (n,) and "
                 "gravity (2,). Assign a dict (some or all keys) to change them.");
  c.def("__repr__", [](const Robot& r) {
    return fmt::format("<underact.Robot '{}' n={} r={} backend={}>", r.spec().name, r.n(), r.r(),
                       r.backend());
  });
  bind_methods(c);

  m.def(
      "load",
      [](const py::object& path, const py::object& backend) {
        const std::string p = py::str(py::module_::import("os").attr("fspath")(path));
        const Backend b = parse_backend(backend);
        return std::make_unique<Robot>(p, b);
      },
      py::arg("path"), py::arg("backend") = py::none(),
      "Loads a robot spec (docs/spec.md). backend: None (generated kernels where available, "
      "else the numeric model), 'numeric' or 'generated' (an error if none can be had).");
}

}  // namespace underact::python
