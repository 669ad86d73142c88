// libFuzzer harness: the experiment loader (runtime/rt/experiment_config.h) on arbitrary text.
// The text is taken to sit in experiments/, so `scenario: ../scenarios/EJn.yaml` resolves.
#include "fuzz/fuzz_input.h"
#include "runtime/rt/experiment_config.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return underact::fuzz::check_loader(data, size, [](const std::string& text) {
    underact::rt::parse_experiment(text, UNDERACT_SOURCE_DIR "/experiments/fuzz.yaml");
  });
}
