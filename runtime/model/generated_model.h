// The generated backend of ArmModel: a robot's compiled-in kernels (through its KernelTable),
// and the registry of the robots compiled into this runtime (robots/*.yaml).
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "runtime/model/arm_model.h"
#include "runtime/model/kernel_table.h"

namespace underact::model {

/// Whether `table`'s kernels were generated for this spec's structure: the same joints,
/// actuated set, q_c and x_a, and the same structure hash (axis signs and which kinds of offset
/// the general geometry has). Empty if so, else the first difference.
std::string kernel_mismatch(const KernelTable& table, const description::RobotSpec& spec);

/// Where the offsets of the general geometry sit in NAME_params (docs/abi.md, "Parameters"), in
/// doubles from its start; -1 where the spec does not have that kind. size: all its doubles.
struct ParamsLayout {
  std::size_t size = 0;
  std::ptrdiff_t zero_offset = -1, length_across = -1, com_across = -1;
};
ParamsLayout params_layout(const description::RobotSpec& spec);

/// An ArmModel over generated kernels. Throws std::invalid_argument if `table` does not match
/// `spec` (kernel_mismatch) or is baked (its kernels would ignore `params`). `owner` keeps the
/// table's code loaded (kernel_cache.h) for as long as the model lives.
std::unique_ptr<ArmModel> make_generated_model(const KernelTable& table,
                                               const description::RobotSpec& spec,
                                               const Params& params,
                                               std::shared_ptr<const void> owner = nullptr);

/// The robots compiled into this runtime.
const std::vector<const KernelTable*>& compiled_robots();
/// The compiled-in robot of that name, or null.
const KernelTable* find_compiled_robot(std::string_view name);

}  // namespace underact::model
