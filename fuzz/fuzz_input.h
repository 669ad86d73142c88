// What every loader harness checks: an input either loads or is refused with a SpecError whose
// text is `FILE...: error: ...`. Any other exception, a crash, a hang or a sanitizer report is a
// finding (libFuzzer stops on it; the replay driver returns nonzero).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "description/yaml_node.h"

namespace underact::fuzz {

/// Runs `load(text)` and aborts unless it returns or throws a well-formed SpecError.
template <class Load>
int check_loader(const std::uint8_t* data, std::size_t size, Load load) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    load(text);
  } catch (const description::SpecError& e) {
    if (std::string(e.what()).find(": error: ") == std::string::npos) std::abort();
  }
  return 0;
}

}  // namespace underact::fuzz
