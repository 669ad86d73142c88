// libFuzzer harness: the scenario loader (runtime/sim/scenario.h) on arbitrary text. The text is
// taken to sit in scenarios/, so the shipped scenarios' `robot: ../robots/...` resolve.
#include "fuzz/fuzz_input.h"
#include "runtime/sim/scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return underact::fuzz::check_loader(data, size, [](const std::string& text) {
    underact::sim::parse_scenario(text, UNDERACT_SOURCE_DIR "/scenarios/fuzz.yaml");
  });
}
