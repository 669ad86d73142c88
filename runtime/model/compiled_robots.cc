// The registry of the robots compiled into the runtime: one kernel table per
// underact_add_robot() of robots/, listed by CMake in compiled_robots.inc.
#include "runtime/model/generated_model.h"

#define UNDERACT_ROBOT(NAME) UNDERACT_DECLARE_KERNEL_TABLE(NAME)
#include "compiled_robots.inc"
#undef UNDERACT_ROBOT

namespace underact::model {

const std::vector<const KernelTable*>& compiled_robots() {
#define UNDERACT_ROBOT(NAME) &kernel_table_##NAME(),
  static const std::vector<const KernelTable*> robots = {
#include "compiled_robots.inc"
  };
#undef UNDERACT_ROBOT
  return robots;
}

const KernelTable* find_compiled_robot(std::string_view name) {
  for (const KernelTable* t : compiled_robots())
    if (name == t->name) return t;
  return nullptr;
}

}  // namespace underact::model
