// libFuzzer harness: a log as `underact identify` reads it (runtime/io/csv.h, then
// runtime/ident/identification.h for uarm2) on arbitrary text. An input is identified from or
// refused with a CsvError or an IdentificationError naming the file; any other exception, a
// crash, a hang or a sanitizer report is a finding.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "description/robot_description.h"
#include "runtime/ident/identification.h"
#include "runtime/io/csv.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace underact;
  static const description::RobotSpec spec =
      description::load_robot_description(UNDERACT_SOURCE_DIR "/robots/uarm2.yaml");
  static const std::unique_ptr<model::ArmModel> model =
      model::make_numeric_model(spec, model::Params::from_spec(spec));
  const std::string text(reinterpret_cast<const char*>(data), size);
  auto names_file = [](const char* what) {
    if (std::string(what).rfind("fuzz.csv", 0) != 0) std::abort();
  };
  try {
    const ident::LogSamples s = ident::log_samples(io::parse_csv(text, "fuzz.csv"), spec);
    ident::identify(*model, {s}, nullptr, {}, Eigen::VectorXd::Zero(2), Eigen::VectorXd::Zero(2));
  } catch (const io::CsvError& e) {
    names_file(e.what());
  } catch (const ident::IdentificationError& e) {
    names_file(e.what());
  }
  return 0;
}
