// A sweep's figures: the heat map's cells are the means over their cases (the share converged,
// failed cases counted as not converged), the success curve per scenario, and the scripts.
#include "runtime/report/sweep_figures.h"

#include <catch2/catch.hpp>

#include "tests/runtime/sweep/sweep_test_support.h"

using namespace underact;
using underact::io::Json;
using underact::testing::kScenarios;
using underact::testing::read_file;
using underact::testing::temp_dir;
using underact::testing::write_sweep;

TEST_CASE("a sweep's heat map and success curve from its cases", "[report][sweep]") {
  const std::string dir = temp_dir();
  const sweep::Sweep sw = sweep::load_sweep(
      write_sweep(dir, "fig",
                  "scenario: " + kScenarios +
                      "J1.yaml\n"
                      "axes:\n"
                      "  - {key: delta, values: [1, 2]}\n"
                      "  - {key: friction_smoothing_rad_s, values: [0.01, 0.02]}\n"
                      "  - {key: 'initial_deg[1]', uniform: [80, 100]}\n"
                      "samples: 2\n"
                      "figures:\n"
                      "  - {heatmap: [delta, friction_smoothing_rad_s]}\n"
                      "  - {heatmap: [delta, friction_smoothing_rad_s], value: settle_time_s}\n"
                      "  - {success: delta}\n"));
  // 8 cases: (delta, smoothing, sample) with delta slowest. Case 1 fails, case 2 does not converge.
  std::vector<sweep::CaseResult> results(8);
  for (int i = 0; i < 8; ++i)
    results[i] = {true, true, "", Json{{"converged", true}, {"settle_time_s", 1.0 + i}}};
  results[1] = {true, false, "no scale", Json()};
  results[2].summary["converged"] = false;
  results[2].summary["settle_time_s"] = nullptr;
  const sweep::CaseTable table = sweep::case_table(sw, results);
  const auto figs = report::sweep_figures(sw, table, dir + "/figures");
  REQUIRE(figs.size() == 3);
  CHECK(figs[0].name == "heatmap_delta_friction_smoothing_rad_s_converged");
  // Cells (ix = delta, iy = smoothing): (0,0) cases 0, 1 -> 1 of 2; (0,1) cases 2, 3 -> 1 of 2.
  CHECK(read_file(dir + "/figures/data/heatmap_delta_friction_smoothing_rad_s_converged_J1.csv") ==
        "ix,iy,value\n0,0,0.5\n1,0,1\n0,1,0.5\n1,1,1\n");
  // Settle times: failed and null left out: (0,0) case 0 only (1); (0,1) case 3 (4); (1,0) cases
  // 4, 5 (5.5); (1,1) cases 6, 7 (7.5).
  CHECK(read_file(dir +
                  "/figures/data/heatmap_delta_friction_smoothing_rad_s_settle_time_s_J1.csv") ==
        "ix,iy,value\n0,0,1\n1,0,5.5\n0,1,4\n1,1,7.5\n");
  CHECK(read_file(dir + "/figures/data/success_delta.csv") == "x,s0\n1,0.5\n2,1\n");
  const std::string script = report::gnuplot_script(figs[0]);
  CHECK(script.find("with image") != std::string::npos);
  CHECK(script.find("set xtics (\"1\" 0, \"2\" 1)") != std::string::npos);
  CHECK(script.find("friction\\\\_smoothing") !=
        std::string::npos);  // `_` is literal, not a subscript
  CHECK(script.find("written by `underact sweep`") != std::string::npos);
}
