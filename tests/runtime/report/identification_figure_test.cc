// The identification figure: its data files (the torques as given; each parameter's relative
// error and 2 sigma in percent of its reference, none for a zero reference), its script (a panel
// per actuated joint, the parameters' panel with their names literal), and the PNG draw_png
// renders whole or not at all.
#include "runtime/report/identification_figure.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "tests/support/run_command.h"

using namespace underact::report;
using underact::testing::read_file;
using underact::testing::temp_dir;
namespace fs = std::filesystem;

namespace {

IdentificationFigureData small_data() {
  IdentificationFigureData d;
  d.robot = "arm_2";
  d.log = "run_1.csv";
  d.t = {0.0, 0.01, 0.02};
  d.torques = {{"q_1", {0.5, 0.75, 1.0}, {0.45, 0.8, 1.05}}};
  d.names = {"mx1 + 0.26 m2", "my_1", "fc1"};
  d.estimate = {0.26, 0.002, 0.16};
  d.deviation = {0.004, 0.001, 0.01};
  d.reference = {0.2, 0.0, 0.15};
  d.reference_label = "truth";
  return d;
}

// The rows of a CSV file after its header, split at commas.
std::vector<std::vector<std::string>> csv_rows(const std::string& text, std::string& header) {
  std::istringstream in(text);
  std::getline(in, header);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string c; std::getline(row, c, ',');) cells.push_back(c);
    rows.push_back(cells);
  }
  return rows;
}

bool is_png(const fs::path& file) {
  return read_file(file.string()).rfind("\x89PNG\r\n\x1a\n", 0) == 0;
}

}  // namespace

TEST_CASE("the identification figure's data: torques as given, errors in % of the reference",
          "[report][identification]") {
  const fs::path dir = temp_dir();
  const IdentificationFigureData d = small_data();
  const Figure f = identification_figure(d, dir);
  CHECK(f.name == "identification");
  REQUIRE(f.panels.size() == 2);  // one actuated joint, then the parameters
  std::string header;
  const auto torques = csv_rows(read_file((dir / "data/torques.csv").string()), header);
  CHECK(header == "t,logged_0,predicted_0");
  REQUIRE(torques.size() == d.t.size());
  for (std::size_t k = 0; k < d.t.size(); ++k) {
    CHECK(std::stod(torques[k][0]) == d.t[k]);
    CHECK(std::stod(torques[k][1]) == d.torques[0].logged[k]);
    CHECK(std::stod(torques[k][2]) == d.torques[0].predicted[k]);
  }
  const auto params = csv_rows(read_file((dir / "data/parameters.csv").string()), header);
  CHECK(header == "k,estimate,deviation,reference,error_pct,two_sigma_pct");
  REQUIRE(params.size() == d.names.size());
  for (std::size_t k = 0; k < d.names.size(); ++k) {
    INFO(d.names[k]);
    CHECK(std::stod(params[k][1]) == d.estimate[k]);
    if (d.reference[k] == 0) {  // no relative error: NaN, which gnuplot leaves out
      CHECK(params[k][4] == "nan");
      CHECK(params[k][5] == "nan");
      continue;
    }
    const double ref = std::abs(d.reference[k]);
    CHECK(std::stod(params[k][4]) == Approx(100 * (d.estimate[k] - d.reference[k]) / ref));
    CHECK(std::stod(params[k][5]) == Approx(200 * d.deviation[k] / ref));
  }
}

TEST_CASE("the identification figure's script: literal names, the zero reference as text",
          "[report][identification]") {
  const fs::path dir = temp_dir();
  const std::string s = gnuplot_script(identification_figure(small_data(), dir));
  CHECK(s.find("written by `underact identify`") != std::string::npos);
  CHECK(s.find("set multiplot layout 2,1") != std::string::npos);
  CHECK(s.find("arm\\\\_2 identified: torques on run\\\\_1.csv") != std::string::npos);
  CHECK(s.find("(a) q\\\\_1: torque") != std::string::npos);
  CHECK(s.find("\"mx1 + 0.26 m2\" 0, \"my\\\\_1\" 1, \"fc1\" 2") != std::string::npos);
  CHECK(s.find("against the truth") != std::string::npos);
  CHECK(s.find("set yrange [*<0:0<*]") != std::string::npos);  // the bars' base, 0, in view
  CHECK(s.find("(estimate − truth) / |truth| (%)") != std::string::npos);
  CHECK(s.find("set label \"0.002\\n± 0.002\\n(truth 0)\" at 1, graph") != std::string::npos);
  CHECK(s.find("using \"k\":\"error_pct\":\"two_sigma_pct\" with yerrorbars pt 7") !=
        std::string::npos);
  IdentificationFigureData bad = small_data();
  bad.deviation.pop_back();
  CHECK_THROWS_AS(identification_figure(bad, dir), std::invalid_argument);
  bad = small_data();
  bad.torques[0].predicted.pop_back();
  CHECK_THROWS_WITH(identification_figure(bad, dir), Catch::Contains("joint 'q_1'"));
}

TEST_CASE("draw_png renders the identification figure as one PNG, or leaves nothing",
          "[report][identification]") {
  const fs::path dir = temp_dir();
  const fs::path png = dir / "id.png";
  const auto make = [](const fs::path& at) { return identification_figure(small_data(), at); };
  CHECK_THROWS_AS(draw_png(png, make, "no-such-gnuplot"), GnuplotMissing);
  CHECK(fs::is_empty(dir));  // the folder of the script and the data removed
  // A file where the PNG's folder should be: its folder beside it cannot be made.
  const fs::path other = temp_dir();
  underact::testing::write_file((other / "file").string(), "");
  CHECK_THROWS_WITH(draw_png(other / "file" / "id.png", make),
                    "cannot write '" + (other / "file" / "id.png").string() + "': Not a directory");
  if (find_program("gnuplot").empty()) {
    WARN("gnuplot is not on PATH: the PNG is not drawn");  // Catch2 2 has no SKIP
    return;
  }
  draw_png(png, make);
  CHECK(is_png(png));
  CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator()) == 1);
}
