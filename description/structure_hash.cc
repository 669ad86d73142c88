#include "description/structure_hash.h"

#include <fmt/format.h>

namespace underact::description {

std::string structure_hash(const RobotSpec& spec) {
  std::string text = fmt::format("underact {}\nname {}\njoints", kUnderactVersion, spec.name);
  for (const auto& j : spec.joints) text += j.actuated ? " a" : " p";
  text += "\ncontrolled";
  for (int k : spec.controlled) text += fmt::format(" {}", k);
  text += "\ncartesian";
  for (int k : spec.cartesian) text += fmt::format(" {}", k);
  // The general geometry (docs/spec.md, "Frames"): the axis signs are folded into the kernels,
  // and each kind of offset is either a parameter or an exact zero. Absent from the text of an
  // arm without it, so that such an arm's hash (and generated code) is what it always was.
  if (spec.has_general_geometry()) {
    text += "\naxes";
    for (const auto& j : spec.joints) text += j.axis > 0 ? " +" : " -";
    for (const auto& kind : kOffsetKinds)
      text += fmt::format("\n{} {}", kind.field, int((spec.*kind.present)()));
  }
  return fmt::format("{:016x}", fnv1a(text));
}

}  // namespace underact::description
