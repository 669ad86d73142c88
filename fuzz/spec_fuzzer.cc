// libFuzzer harness: the robot spec loader (spec/robot_spec.h) on arbitrary text.
#include "fuzz/fuzz_input.h"
#include "spec/robot_spec.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return underact::fuzz::check_loader(data, size, [](const std::string& text) {
    underact::spec::parse_robot_spec(text, "fuzz.yaml");
  });
}
