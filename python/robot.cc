#include "python/robot.h"

#include <fmt/format.h>
#include <pybind11/stl.h>

#include <cmath>
#include <stdexcept>
#include <string_view>

#include "description/robot_description.h"
#include "python/batch.h"
#include "runtime/model/kernel_registry.h"
#include "runtime/model/linearization.h"
#include "runtime/model/params.h"

namespace underact::python {

py::array_t<double> to_array(const Eigen::Ref<const Eigen::VectorXd>& v) {
  py::array_t<double> a(v.size());
  Eigen::Map<Eigen::VectorXd>(a.mutable_data(), v.size()) = v;
  return a;
}

/// A matrix as a C-order NumPy array.
py::array_t<double> to_matrix(const Eigen::MatrixXd& m) {
  py::array_t<double> a({m.rows(), m.cols()});
  Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
      a.mutable_data(), m.rows(), m.cols()) = m;
  return a;
}

namespace {

using CVec = Eigen::Map<const Eigen::VectorXd>;
using Vec = Eigen::Map<Eigen::VectorXd>;

/// How a parameter is checked: the spec loader's rule for its key (docs/cli.md, "Input files
/// and limits"). A length's and a COM's along part has any sign: the loader's `[along, across]`
/// form (docs/spec.md, "Frames") and the URDF reader give any value within the limit, and the
/// number form's positive length and non-negative COM are among them.
struct ParamRule {
  const char* key;
  Eigen::VectorXd model::Params::*field;  // null: gravity
  double max;
  bool is_signed;  // within ±max; else positive and at most max
};

const ParamRule kParamRules[] = {
    {"mass", &model::Params::mass, description::kMaxMass, false},
    {"inertia", &model::Params::inertia, description::kMaxInertia, false},
    {"length", &model::Params::length, description::kMaxLength, true},
    {"com", &model::Params::com, description::kMaxLength, true},
    {"gravity", nullptr, description::kMaxGravity, true},
};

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

model::Backend parse_backend(const py::object& backend) {
  if (backend.is_none()) return model::Backend::best;
  if (py::isinstance<py::str>(backend)) {
    const std::string text = backend.cast<std::string>();
    if (text == "numeric") return model::Backend::numeric;
    if (text == "generated") return model::Backend::generated;
  }
  throw py::value_error(fmt::format("backend: {} is not a backend (None, 'numeric' or 'generated')",
                                    py::repr(backend).cast<std::string>()));
}

Robot::Robot(const std::string& path, model::Backend backend, bool derivatives)
    : spec_(description::load_robot_description(path)) {
  try {
    model_ = model::make_model(spec_, model::Params::from_spec(spec_), backend, derivatives);
  } catch (const std::invalid_argument& e) {
    throw py::value_error(fmt::format("backend='generated': {}", e.what()));
  }
}

py::dict Robot::params() const {
  std::lock_guard<std::mutex> lock(mutex_);
  const model::Params& p = model_->params();
  py::dict d;
  for (const ParamRule& rule : kParamRules)
    d[rule.key] = to_array(rule.field ? p.*rule.field : Eigen::VectorXd(p.gravity));
  return d;
}

void Robot::set_params(const py::dict& values) {
  model::Params p = model_->params();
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

/// Kernel `k` of the registry (runtime/model/kernel_registry.h) at every state of `in`, through
/// the model's evaluate on the C ABI's arrays (docs/abi.md): for one state on the NumPy buffers
/// themselves (no copy for generated kernels). A batch goes through ArmModel::evaluate_batch in
/// chunks (for_each_chunk) where the model has a batched kernel for it (compiled in or loaded at
/// run time, both built with libmvec's vector sin and cos where the platform has it), M from
/// the batched dynamics at qd = 0 (the zeroed scratch, b into the rest of it); else state by
/// state.
py::object evaluate(Robot& robot, model::KernelId k, const Inputs& in) {
  const model::KernelInfo& info = model::kernel_info(k);
  model::ArmModel& m = robot.model();
  const int inputs = model::array_count(info.inputs), outputs = model::array_count(info.outputs);
  std::array<Outputs::Shape, Outputs::kMaxResults> shapes{};
  for (int i = 0; i < outputs; ++i) {
    const model::ArrayShape s = m.array_shape(k, inputs + i);
    shapes[static_cast<std::size_t>(i)] = {s.rows, s.cols > 0 ? s.cols : -1};
  }
  Outputs out(in, shapes.data(), static_cast<std::size_t>(outputs), info.status);
  if (in.batched() && m.batched(k)) {
    for_each_chunk(in, out, robot.mutex(), 0,
                   [&](int count, const double* const* a, double* const* r, int* status, double*) {
                     m.evaluate_batch(k, count, a, r, status);
                   });
  } else if (in.batched() && k == model::KernelId::mass_matrix &&
             m.batched(model::KernelId::dynamics)) {
    const int n = m.dof();
    for_each_chunk(in, out, robot.mutex(), 2 * n,
                   [&](int count, const double* const* a, double* const* r, int*, double* extra) {
                     const double* x[] = {a[0], extra};
                     double* y[] = {r[0], extra + n * kChunk};
                     m.evaluate_batch(model::KernelId::dynamics, count, x, y, nullptr);
                   });
  } else {
    for_each_state(in, robot.mutex(), [&](py::ssize_t j) {
      std::array<const double*, model::kMaxKernelInputs> x{};
      std::array<double*, model::kMaxKernelOutputs> y{};
      for (int i = 0; i < inputs; ++i) x[static_cast<std::size_t>(i)] = in.at(i, j);
      for (int i = 0; i < outputs; ++i) y[static_cast<std::size_t>(i)] = out.at(i, j);
      const int status = m.evaluate(k, x.data(), y.data());
      if (info.status) out.set_status(j, status);
    });
  }
  return out.result();
}

/// One method per kernel of the registry: its inputs as arguments (one state or N), its
/// outputs (and status) as the result, its entry's docstring.
void bind_methods(py::class_<Robot>& c) {
  using O = py::object;
  // The arguments' names, kept for as long as the module (pybind11 keeps the pointers).
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const model::KernelInfo& e : model::kKernels)
      for (int i = 0; i < model::array_count(e.inputs); ++i)
        v.emplace_back(model::array_name(e.inputs, i));
    return v;
  }();
  std::size_t next_name = 0;
  for (const model::KernelInfo& e : model::kKernels) {
    const model::KernelId k = e.id;
    // Argument i of robot r with value h: its name and width.
    auto arg = [k](Robot& r, int i, const py::handle& h) {
      return std::pair{h, Arg{model::array_name(model::kernel_info(k).inputs, i),
                              r.model().array_shape(k, i).rows}};
    };
    auto check = [k](Robot& r) {
      const model::KernelInfo& e = model::kernel_info(k);
      if (!r.model().has_kernel(k))
        throw py::value_error(
            e.available == model::Availability::spatial
                ? fmt::format("{}: robot '{}' is planar (a spatial arm's kernel)", e.name,
                              r.spec().name)
            : e.available == model::Availability::derivatives
                ? fmt::format("{}: the kernels of robot '{}' were generated without their "
                              "derivatives (backend='numeric' has them; an arm not compiled "
                              "in gets them with load(..., derivatives=True))",
                              e.name, r.spec().name)
            : e.available == model::Availability::regressor
                ? fmt::format("{}: the kernels of robot '{}' were generated without their "
                              "regressor (underact-gen --regressor; or backend='numeric')",
                              e.name, r.spec().name)
                : fmt::format("{}: robot '{}' has no Cartesian law (n = {} > 3)", e.name,
                              r.spec().name, r.n()));
    };
    const char* first = names[next_name].c_str();
    switch (model::array_count(e.inputs)) {
      case 1:
        c.def(
            e.name,
            [=](Robot& r, const O& a) {
              check(r);
              return evaluate(r, k, Inputs{arg(r, 0, a)});
            },
            py::arg(first), e.doc);
        break;
      case 2:
        c.def(
            e.name,
            [=](Robot& r, const O& a, const O& b) {
              check(r);
              return evaluate(r, k, Inputs{arg(r, 0, a), arg(r, 1, b)});
            },
            py::arg(first), py::arg(names[next_name + 1].c_str()), e.doc);
        break;
      case 3:
        c.def(
            e.name,
            [=](Robot& r, const O& a, const O& b, const O& d) {
              check(r);
              return evaluate(r, k, Inputs{arg(r, 0, a), arg(r, 1, b), arg(r, 2, d)});
            },
            py::arg(first), py::arg(names[next_name + 1].c_str()),
            py::arg(names[next_name + 2].c_str()), e.doc);
        break;
      default:
        throw std::logic_error(fmt::format("{}: a kernel of {} inputs", e.name, e.inputs));
    }
    next_name += static_cast<std::size_t>(model::array_count(e.inputs));
  }
}

/// `value` as a vector of `size` numbers (None: zeros); py::value_error naming `what` otherwise.
Eigen::VectorXd vector_arg(const char* what, const py::object& value, int size) {
  if (value.is_none()) return Eigen::VectorXd::Zero(size);
  const Array a = Array::ensure(value);
  if (!a || a.ndim() != 1 || a.shape(0) != size)
    throw py::value_error(fmt::format("{}: expected {} numbers", what, size));
  return CVec(a.data(), size);
}

/// `braked` of linearize(): passive joints by name or 0-based index.
std::vector<int> braked_joints(const Robot& r, const py::iterable& braked) {
  std::vector<int> joints;
  for (const py::handle& h : braked) {
    int found = -1;
    if (py::isinstance<py::str>(h)) found = r.spec().find_joint(h.cast<std::string>());
    if (py::isinstance<py::int_>(h) && h.cast<long>() >= 0 && h.cast<long>() < r.n())
      found = static_cast<int>(h.cast<long>());
    if (found < 0)
      throw py::value_error(
          fmt::format("braked: {} is no joint of robot '{}' (a name, or an "
                      "index 0..{})",
                      py::repr(h).cast<std::string>(), r.spec().name, r.n() - 1));
    joints.push_back(found);
  }
  return joints;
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
      "spatial", [](const Robot& r) { return r.spec().spatial; },
      "A spatial arm (any joint axes; tip_rotation, and J with 6 rows: linear, then angular).");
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
        for (int i : r.partition().cartesian)
          xyz.push_back(description::task_coordinate_name(i, r.spec().spatial));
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
  c.def(
      "linearize",
      [](Robot& r, const py::object& q, const py::object& qd, const py::object& tau,
         const py::iterable& braked, const py::object& dt) {
        const Eigen::VectorXd x = vector_arg("q", q, r.n()), v = vector_arg("qd", qd, r.n());
        const Eigen::VectorXd u = vector_arg("tau", tau, r.r());
        const std::vector<int> locked = braked_joints(r, braked);
        const double period = dt.is_none() ? 0.0 : dt.cast<double>();
        if (!dt.is_none() && !(period > 0.0))
          throw py::value_error(fmt::format("dt: expected a period > 0 s, got {}", period));
        model::LinearModel m;
        {
          std::lock_guard<std::mutex> lock(r.mutex());
          m = linearize(r.model(), x, v, u, locked);  // std::invalid_argument: ValueError
        }
        if (period > 0.0) m = discretize(m, period);
        const model::Controllability k = controllability(m);
        const std::vector<std::string> all = joint_names(r.spec());
        py::dict d;
        d["joints"] = names(m.joints, all);
        d["inputs"] = names(m.inputs, all);
        d["A"] = to_matrix(m.A);
        d["B"] = to_matrix(m.B);
        d["qdd"] = to_array(m.qdd);
        d["dt"] = period > 0.0 ? py::object(py::float_(period)) : py::none();
        d["derivatives"] = m.derivatives;
        py::dict kd;
        kd["rank"] = k.rank;
        kd["size"] = k.size;
        kd["smallest_singular_value"] = k.smallest;
        kd["largest_singular_value"] = k.largest;
        kd["rank_threshold"] = k.threshold;
        d["controllability"] = kd;
        return d;
      },
      py::arg("q"), py::arg("qd") = py::none(), py::arg("tau") = py::none(),
      py::arg("braked") = py::tuple(), py::arg("dt") = py::none(),
      "The linearisation x' = A x + B tau_a of eq. (1) about (q, qd) with the actuated joints' "
      "torques tau (r; None: zeros), as `underact linearize` (docs/linearization.md): a dict of "
      "joints (the state x = (q, qd) of these), inputs (B's columns), A, B, qdd, dt (None: "
      "continuous time; else the zero-order-hold period), derivatives ('kernels' or 'central "
      "differences') and controllability (rank, size, smallest_singular_value, ...). braked: "
      "passive joints (names or indices) locked by their brakes.");

  m.def(
      "load",
      [](const py::object& path, const py::object& backend, bool derivatives) {
        const model::Backend b = parse_backend(backend);
        return std::make_unique<Robot>(fs_path(path), b, derivatives);
      },
      py::arg("path"), py::arg("backend") = py::none(), py::arg("derivatives") = false,
      "Loads a robot spec (docs/spec.md). backend: None (generated kernels where available, "
      "else the numeric model), 'numeric' or 'generated' (an error if none can be had). "
      "derivatives: kernels generated at run time for an arm not compiled in carry their "
      "derivative kernels too (a longer first load; docs/python.md).");
}

}  // namespace underact::python
