// The generator's pipeline: spec → symbols → kernel IR (derive) → optimised IR → text (emit).
#pragma once

#include <string>
#include <vector>

#include "description/robot_spec.h"
#include "generator/emitter.h"
#include "generator/kernels.h"
#include "generator/optimiser.h"

namespace underact::gen {

struct GenerateOptions {
  bool bake = false;        ///< fold the spec's parameter values in as constants
  bool lagrangian = false;  ///< M, b and dynamics from the Lagrangian formula (for comparison)
  ForwardDynamics forward_dynamics = ForwardDynamics::automatic;  ///< LDL^T, ABA or by critical path
  /// also the derivative kernels (inverse_dynamics_derivatives, forward_dynamics_derivatives);
  /// without, their table pointers are NULL (docs/generator.md, "Derivative kernels")
  bool derivatives = false;
};

struct KernelStats {
  std::string name;
  OpCount ops;
  std::string method;   ///< of a kernel derived more than one way ("LDL^T", "ABA"), else empty
  bool emitted = true;  ///< false for the costlier method, counted but not emitted
};

struct Generated {
  std::vector<GeneratedFile> files;
  std::vector<KernelStats> kernels;
  double derive_s = 0, optimise_s = 0, emit_s = 0;  ///< wall time of each stage
};

Generated generate(const description::RobotSpec& spec, const GenerateOptions& options = {});

/// `--stats` text: per kernel the operation counts, then the time of each stage.
std::string format_stats(const description::RobotSpec& spec, const Generated& g);

}  // namespace underact::gen
