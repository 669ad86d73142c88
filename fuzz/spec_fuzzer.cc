// libFuzzer harness: the robot spec loader (description/robot_spec.h) on arbitrary text.
#include "description/robot_spec.h"
#include "fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return underact::fuzz::check_loader(data, size, [](const std::string& text) {
    underact::description::parse_robot_spec(text, "fuzz.yaml");
  });
}
