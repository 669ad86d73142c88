#include "python/robot.h"

#include <fmt/format.h>
#include <pybind11/stl.h>

#include <cmath>
#include <stdexcept>
#include <string_view>

#include "description/robot_description.h"
#include "python/batch.h"
#include "runtime/model/generated_model.h"
#include "runtime/model/params.h"

namespace underact::python {

namespace {

using CVec = Eigen::Map<const Eigen::VectorXd>;
using Vec = Eigen::Map<Eigen::VectorXd>;
using RowMajor = Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>;

/// How a parameter is checked: the spec loader's rule for its key (docs/cli.md, "Input files
/// and limits"). A length's and a COM's along part has any sign: the loader's `[along, across]`
/// form (docs/spec.md, "Frames") and the URDF reader give any value within the limit, and the
/// number form's positive length and non-negative COM are among them.
struct ParamRule {
  const char* key;
  Eigen::VectorXd Params::*field;  // null: gravity
  double max;
  bool is_signed;  // within ±max; else positive and at most max
};

const ParamRule kParamRules[] = {
    {"mass", &Params::mass, description::kMaxMass, false},
    {"inertia", &Params::inertia, description::kMaxInertia, false},
    {"length", &Params::length, description::kMaxLength, true},
    {"com", &Params::com, description::kMaxLength, true},
    {"gravity", nullptr, description::kMaxGravity, true},
};

py::array_t<double> to_array(const Eigen::Ref<const Eigen::VectorXd>& v) {
  py::array_t<double> a(v.size());
  Vec(a.mutable_data(), v.size()) = v;
  return a;
}

void check_param(const ParamRule& rule, int i, double v) {
  const bool ok = std::isfinite(v) && (rule.is_signed ? v >= -rule.max : v > 0.0) && v <= rule.max;
  if (ok) return;
  const std::string what = rule.is_signed ? fmt::format("within ±{}", rule.max)
                                          : fmt::format("positive and at most {}", rule.max);
  throw py::value_error(fmt::format("params['{}'][{}]: must be {}, got {}", rule.key, i, what, v));
}

}  // namespace

std::string fs_path(const py::handle& path) {
  return py::module_::import("os").attr("fsdecode")(path).cast<std::string>();
}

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

Robot::Robot(const std::string& path, Backend backend)
    : spec_(description::load_robot_description(path)) {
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
  // The loader's one rule that joins two numbers: the next joint not on the joint's own axis.
  for (int i = 0; i < n(); ++i)
    if (std::hypot(p.length[i], p.length_across[i]) == 0.0)
      throw py::value_error(fmt::format(
          "params['length'][{}]: 0 puts the next joint on joint '{}''s axis (the link has no "
          "across part)",
          i, spec_.joints[i].name));
  std::lock_guard<std::mutex> lock(mutex_);
  model_->set_params(p);
}

namespace {

// The methods run through one of two adapters with the C ABI's signatures (row-major arrays,
// docs/abi.md), so each is written once: GeneratedCalls calls a generated model's kernels
// directly on the NumPy buffers (no copy, no virtual call per state); ModelCalls goes through
// ArmModel (the numeric backend), copying M and J from its column-major scratch.

struct GeneratedCalls {
  const KernelTable& t;
  const void* p;
  void mass_matrix(const double* q, double* M) { t.mass_matrix(p, q, M); }
  void bias(const double* q, const double* qd, double* b) { t.bias(p, q, qd, b); }
  void dynamics(const double* q, const double* qd, double* M, double* b) {
    t.dynamics(p, q, qd, M, b);
  }
  void forward_dynamics(const double* q, const double* qd, const double* tau, double* qdd) {
    t.forward_dynamics(p, q, qd, tau, qdd);
  }
  void braked_forward_dynamics(const double* q, const double* qd, const double* tau, double* qa_dd,
                               double* hold) {
    t.braked_forward_dynamics(p, q, qd, tau, qa_dd, hold);
  }
  void tip(const double* q, double* x) { t.tip(p, q, x); }
  void jacobian(const double* q, double* J) { t.jacobian(p, q, J); }
  void jacobian_dot_qd(const double* q, const double* qd, double* a) {
    t.jacobian_dot_qd(p, q, qd, a);
  }
  int joint_torque(const double* q, const double* qd, const double* acc, double* tau_a) {
    return t.joint_torque(p, q, qd, acc, tau_a);  // eq. (20)
  }
  int braked_torque(const double* q, const double* qd, const double* acc, double* tau_a) {
    return t.braked_torque(p, q, qd, acc, tau_a);  // eq. (21)
  }
  int cartesian_torque(const double* q, const double* qd, const double* acc, double* tau_a) {
    return t.cartesian_torque(p, q, qd, acc, tau_a);  // eq. (12)
  }
};

struct ModelCalls {
  ArmModel& m;
  Eigen::MatrixXd& M_;  // n x n scratch
  Eigen::MatrixXd& J_;  // 3 x n scratch
  int n = m.dof(), r = m.partition().r(), p = m.partition().p();

  void mass_matrix(const double* q, double* M) {
    m.mass_matrix(CVec(q, n), M_);
    RowMajor(M, n, n) = M_;
  }
  void bias(const double* q, const double* qd, double* b) {
    Vec bv(b, n);
    m.bias(CVec(q, n), CVec(qd, n), bv);
  }
  void dynamics(const double* q, const double* qd, double* M, double* b) {
    Vec bv(b, n);
    m.dynamics(CVec(q, n), CVec(qd, n), M_, bv);
    RowMajor(M, n, n) = M_;
  }
  void forward_dynamics(const double* q, const double* qd, const double* tau, double* qdd) {
    Vec v(qdd, n);
    m.forward_dynamics(CVec(q, n), CVec(qd, n), CVec(tau, n), v);
  }
  void braked_forward_dynamics(const double* q, const double* qd, const double* tau, double* qa_dd,
                               double* hold) {
    Vec a(qa_dd, r), h(hold, p);
    m.braked_forward_dynamics(CVec(q, n), CVec(qd, n), CVec(tau, n), a, h);
  }
  void tip(const double* q, double* x) {
    Vec v(x, 3);
    m.tip(CVec(q, n), v);
  }
  void jacobian(const double* q, double* J) {
    m.jacobian(CVec(q, n), J_);
    RowMajor(J, 3, n) = J_;
  }
  void jacobian_dot_qd(const double* q, const double* qd, double* a) {
    Vec v(a, 3);
    m.jacobian_dot_qd(CVec(q, n), CVec(qd, n), v);
  }
  using Law = int (ArmModel::*)(const VecRef&, const VecRef&, const VecRef&,
                                Eigen::Ref<Eigen::VectorXd>);
  int law(Law f, const double* q, const double* qd, const double* acc, double* tau_a) {
    Vec v(tau_a, r);
    return (m.*f)(CVec(q, n), CVec(qd, n), CVec(acc, r), v);
  }
  int joint_torque(const double* q, const double* qd, const double* acc, double* tau_a) {
    return law(&ArmModel::joint_torque, q, qd, acc, tau_a);  // eq. (20)
  }
  int braked_torque(const double* q, const double* qd, const double* acc, double* tau_a) {
    return law(&ArmModel::braked_torque, q, qd, acc, tau_a);  // eq. (21)
  }
  int cartesian_torque(const double* q, const double* qd, const double* acc, double* tau_a) {
    return law(&ArmModel::cartesian_torque, q, qd, acc, tau_a);  // eq. (12)
  }
};

/// Evaluates `f(calls, in, out, k)` (returning a status, or void) at every state of `in`, with
/// the robot's generated kernels where it has them, else through its model. A method with a
/// batched kernel gives `batch(t, p, count, in, out, status, extra)`, which calls it on one
/// chunk of states (for_each_chunk; `extra`: `extra_width` doubles of scratch per state): every
/// batch of generated kernels, compiled in (underact_add_robot) or loaded at run time
/// (underact-gen --shared), both built with libmvec's vector sin and cos where the platform has
/// it, goes through it.
template <class F, class Batch = std::nullptr_t>
py::object evaluate(Robot& robot, const Inputs& in, std::initializer_list<Outputs::Shape> shapes,
                    F f, Batch batch = nullptr, py::ssize_t extra_width = 0) {
  using Status = decltype(f(std::declval<GeneratedCalls&>(), in, std::declval<Outputs&>(), 0));
  constexpr bool has_status = std::is_same_v<Status, int>;
  Outputs out(in, shapes, has_status);
  auto run = [&](auto& calls) {
    for_each_state(in, robot.mutex(), [&](py::ssize_t k) {
      if constexpr (has_status)
        out.set_status(k, f(calls, in, out, k));
      else
        f(calls, in, out, k);
    });
  };
  if (const KernelTable* t = robot.model().kernels()) {
    const void* p = robot.model().kernel_params();
    if constexpr (!std::is_same_v<Batch, std::nullptr_t>) {
      if (in.batched()) {
        for_each_chunk(in, out, robot.mutex(), extra_width,
                       [&](int count, const double* const* a, double* const* r, int* status,
                           double* extra) { batch(*t, p, count, a, r, status, extra); });
        return out.result();
      }
    }
    GeneratedCalls calls{*t, p};
    run(calls);
  } else {
    ModelCalls calls{robot.model(), robot.M(), robot.J()};
    run(calls);
  }
  return out.result();
}

// The batched kernels (docs/abi.md, "Batched kernels"), as `batch` of evaluate.
using In = const double* const*;
using Out = double* const*;

/// M alone from NAME_dynamics_batch: q̇ = 0 from the zeroed scratch, b into the rest of it.
void mass_matrix_batch(const KernelTable& t, const void* p, int count, In a, Out r, int*,
                       double* extra) {
  t.dynamics_batch(p, count, a[0], extra, r[0], extra + t.dof * kChunk);
}
void dynamics_batch(const KernelTable& t, const void* p, int count, In a, Out r, int*, double*) {
  t.dynamics_batch(p, count, a[0], a[1], r[0], r[1]);
}
void forward_dynamics_batch(const KernelTable& t, const void* p, int count, In a, Out r, int*,
                            double*) {
  t.forward_dynamics_batch(p, count, a[0], a[1], a[2], r[0]);
}

void bind_methods(py::class_<Robot>& c) {
  using py::arg;
  auto q = [](Robot& r, const py::handle& h) { return std::pair{h, Arg{"q", r.n()}}; };
  auto qd = [](Robot& r, const py::handle& h) { return std::pair{h, Arg{"qd", r.n()}}; };
  auto tau = [](Robot& r, const py::handle& h) { return std::pair{h, Arg{"tau", r.n()}}; };
  using O = py::object;

  c.def(
      "mass_matrix",
      [=](Robot& r, const O& q_) {
        return evaluate(
            r, Inputs{q(r, q_)}, {{r.n(), r.n()}},
            [](auto& c, auto& in, auto& out, auto k) { c.mass_matrix(in.at(0, k), out.at(0, k)); },
            mass_matrix_batch, 2 * r.n());
      },
      arg("q"), "M(q), eq. (1): (n, n), or (N, n, n) for q of shape (N, n).");
  c.def(
      "bias",
      [=](Robot& r, const O& q_, const O& qd_) {
        return evaluate(r, Inputs{q(r, q_), qd(r, qd_)}, {{r.n()}},
                        [](auto& c, auto& in, auto& out, auto k) {
                          c.bias(in.at(0, k), in.at(1, k), out.at(0, k));
                        });
      },
      arg("q"), arg("qd"), "b(q, qd) of eq. (1) (Coriolis, centrifugal, gravity): (n,) or (N, n).");
  c.def(
      "dynamics",
      [=](Robot& r, const O& q_, const O& qd_) {
        return evaluate(
            r, Inputs{q(r, q_), qd(r, qd_)}, {{r.n(), r.n()}, {r.n()}},
            [](auto& c, auto& in, auto& out, auto k) {
              c.dynamics(in.at(0, k), in.at(1, k), out.at(0, k), out.at(1, k));
            },
            dynamics_batch);
      },
      arg("q"), arg("qd"), "(M, b) of eq. (1) in one evaluation.");
  c.def(
      "forward_dynamics",
      [=](Robot& r, const O& q_, const O& qd_, const O& tau_) {
        return evaluate(
            r, Inputs{q(r, q_), qd(r, qd_), tau(r, tau_)}, {{r.n()}},
            [](auto& c, auto& in, auto& out, auto k) {
              c.forward_dynamics(in.at(0, k), in.at(1, k), in.at(2, k), out.at(0, k));
            },
            forward_dynamics_batch);
      },
      arg("q"), arg("qd"), arg("tau"),
      "qdd = M^-1 (tau - b), eq. (1) solved with every joint free; tau: all n joints.");
  c.def(
      "braked_forward_dynamics",
      [=](Robot& r, const O& q_, const O& qd_, const O& tau_) {
        return evaluate(r, Inputs{q(r, q_), qd(r, qd_), tau(r, tau_)},
                        {{r.r()}, {r.partition().p()}}, [](auto& c, auto& in, auto& out, auto k) {
                          c.braked_forward_dynamics(in.at(0, k), in.at(1, k), in.at(2, k),
                                                    out.at(0, k), out.at(1, k));
                        });
      },
      arg("q"), arg("qd"), arg("tau"),
      "Every passive joint braked: (qa_dd, hold), eq. (21) solved and the brakes' holding "
      "torques (eq. (2)).");
  c.def(
      "tip",
      [=](Robot& r, const O& q_) {
        return evaluate(r, Inputs{q(r, q_)}, {{3}}, [](auto& c, auto& in, auto& out, auto k) {
          c.tip(in.at(0, k), out.at(0, k));
        });
      },
      arg("q"), "The tip (x, y, phi): (3,) or (N, 3).");
  c.def(
      "jacobian",
      [=](Robot& r, const O& q_) {
        return evaluate(
            r, Inputs{q(r, q_)}, {{3, r.n()}},
            [](auto& c, auto& in, auto& out, auto k) { c.jacobian(in.at(0, k), out.at(0, k)); });
      },
      arg("q"), "J(q) of eq. (7): (3, n) or (N, 3, n).");
  c.def(
      "jacobian_dot_qd",
      [=](Robot& r, const O& q_, const O& qd_) {
        return evaluate(r, Inputs{q(r, q_), qd(r, qd_)}, {{3}},
                        [](auto& c, auto& in, auto& out, auto k) {
                          c.jacobian_dot_qd(in.at(0, k), in.at(1, k), out.at(0, k));
                        });
      },
      arg("q"), arg("qd"), "dJ/dt qd: (3,) or (N, 3).");

  // The three torque laws: the accelerations of r coordinates in, (tau_a, status) out; `call`
  // picks the law of an adapter.
  auto law = [&c, q, qd](const char* name, const char* acc, auto call, auto batched,
                         const char* doc) {
    c.def(
        name,
        [=](Robot& r, const O& q_, const O& qd_, const O& acc_) {
          if (std::string_view(name) == "cartesian_torque" && !r.partition().has_cartesian())
            throw py::value_error(
                fmt::format("cartesian_torque: robot '{}' has no Cartesian law (n = {} > 3)",
                            r.spec().name, r.n()));
          return evaluate(
              r, Inputs{q(r, q_), qd(r, qd_), {acc_, Arg{acc, r.r()}}}, {{r.r()}},
              [call](auto& calls, auto& in, auto& out, auto k) {
                return call(calls, in.at(0, k), in.at(1, k), in.at(2, k), out.at(0, k));
              },
              [batched](const KernelTable& t, const void* p, int count, In a, Out r, int* status,
                        double*) { batched(t)(p, count, a[0], a[1], a[2], r[0], status); });
        },
        arg("q"), arg("qd"), arg(acc), doc);
  };
  law(
      "joint_torque", "qc_dd", [](auto& c, auto... a) { return c.joint_torque(a...); },
      [](const KernelTable& t) { return t.joint_torque_batch; },
      "eq. (20): tau_a for the accelerations qc_dd of q_c (order of `controlled`). Returns "
      "(tau_a, status): tau_a (r,) in the order of `actuated`, status 0, or 1 where M_pd is "
      "singular (tau_a zero there); for N states (N, r) and an (N,) int32 array.");
  law(
      "braked_torque", "qa_dd", [](auto& c, auto... a) { return c.braked_torque(a...); },
      [](const KernelTable& t) { return t.braked_torque_batch; },
      "eq. (21), every passive joint braked: tau_a for the accelerations qa_dd of the actuated "
      "joints (order of `actuated`). Returns (tau_a, status).");
  law(
      "cartesian_torque", "xa_dd", [](auto& c, auto... a) { return c.cartesian_torque(a...); },
      [](const KernelTable& t) { return t.cartesian_torque_batch; },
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
        const Backend b = parse_backend(backend);
        return std::make_unique<Robot>(fs_path(path), b);
      },
      py::arg("path"), py::arg("backend") = py::none(),
      "Loads a robot spec (docs/spec.md). backend: None (generated kernels where available, "
      "else the numeric model), 'numeric' or 'generated' (an error if none can be had).");
}

}  // namespace underact::python
