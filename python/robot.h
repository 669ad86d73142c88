// underact.Robot: one arm's spec and its ArmModel (runtime/model/arm_model.h), the dynamics,
// kinematics and torque laws evaluated on NumPy arrays, one state or N at a time.
#pragma once

#include <pybind11/pybind11.h>

#include <Eigen/Core>
#include <memory>
#include <mutex>
#include <string>

#include "description/robot_spec.h"
#include "runtime/model/arm_model.h"

namespace underact::python {

namespace py = pybind11;

/// A path argument (str, bytes or os.PathLike) as a string: os.fsdecode; TypeError otherwise.
std::string fs_path(const py::handle& path);

/// `backend=` of load() and simulate(): None (the best available), "numeric" or "generated";
/// py::value_error otherwise.
model::Backend parse_backend(const py::object& backend);

class Robot {
 public:
  /// Loads the spec at `path` (SpecError on a bad one) and makes its model on the spec's
  /// parameters (kernels generated at run time with their derivatives where `derivatives`);
  /// py::value_error if `backend` is generated and no kernels can be had.
  Robot(const std::string& path, model::Backend backend, bool derivatives = false);

  const description::RobotSpec& spec() const { return spec_; }
  const model::Partition& partition() const { return model_->partition(); }
  int n() const { return spec_.dof(); }
  int r() const { return model_->partition().r(); }
  const char* backend() const { return model_->backend(); }

  /// {"mass", "inertia", "length", "com": (n,) arrays, "gravity": (2,)}, a copy.
  py::dict params() const;
  /// Replaces the keys given (the others keep their values), each checked against the spec's
  /// limits (docs/spec.md): py::value_error naming the key, index and value.
  void set_params(const py::dict& values);

  /// The model; hold mutex() while using it (its scratch space is shared).
  model::ArmModel& model() { return *model_; }
  std::mutex& mutex() { return mutex_; }

 private:
  description::RobotSpec spec_;
  std::unique_ptr<model::ArmModel> model_;
  mutable std::mutex mutex_;
};

/// Adds Robot and load() to the module.
void bind_robot(py::module_& m);

}  // namespace underact::python
