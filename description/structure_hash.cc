#include "description/structure_hash.h"

#include <fmt/format.h>

#include <cstdint>

namespace underact::description {

std::string structure_hash(const RobotSpec& spec) {
  std::string text = fmt::format("underact {}\nname {}\njoints", kUnderactVersion, spec.name);
  for (const auto& j : spec.joints) text += j.actuated ? " a" : " p";
  text += "\ncontrolled";
  for (int k : spec.controlled) text += fmt::format(" {}", k);
  text += "\ncartesian";
  for (int k : spec.cartesian) text += fmt::format(" {}", k);
  std::uint64_t h = 14695981039346656037ull;  // FNV-1a offset basis
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;  // FNV prime
  }
  return fmt::format("{:016x}", h);
}

}  // namespace underact::description
