// libFuzzer harness: the URDF reader (description/urdf_reader.h) on arbitrary text.
#include "description/urdf_reader.h"
#include "fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return underact::fuzz::check_loader(data, size, [](const std::string& text) {
    underact::description::parse_urdf(text, "fuzz.urdf");
  });
}
