// cases.csv and summary.json of a sweep: the columns come from the run summaries (flattened),
// CSV quoting, the tallies per axis value and the worst cases.
#include "runtime/sweep/outputs.h"

#include <catch2/catch.hpp>

#include "tests/runtime/sweep/sweep_test_support.h"

using namespace underact::sweep;
using underact::io::Json;
using underact::testing::kScenarios;
using underact::testing::temp_dir;
using underact::testing::write_sweep;

namespace {

/// A sweep of two J1 cases and hand-made results.
struct Fixture {
  Sweep sw = load_sweep(write_sweep(temp_dir(), "two",
                                    "scenario: " + kScenarios +
                                        "J1.yaml\n"
                                        "axes:\n  - {key: delta, values: [1, 1.3, 2]}\n"));
  std::vector<CaseResult> results{3};
  Fixture() {
    results[0] = {true, true, "", Json::parse(R"({"scenario":"J1","delta":1.0,"converged":true,
                  "brake_times_s":[1.5],"settle_time_s":2.5,"final_task_error_m":null,"extra":{"a":1}})")};
    results[1] = {true, false, "no \"scale\", at all", Json()};
    results[2] = {true, true, "", Json::parse(R"({"scenario":"J1","delta":2.0,"converged":false,
                  "brake_times_s":[null],"settle_time_s":null,"final_task_error_m":[0.1]})")};
  }
};

}  // namespace

TEST_CASE("cases.csv: inputs, then the summaries' fields flattened", "[sweep]") {
  Fixture f;
  const CaseTable t = case_table(f.sw, f.results);
  const std::vector<std::string> columns{"case",
                                         "scenario",
                                         "delta",
                                         "status",
                                         "error",
                                         "converged",
                                         "brake_times_s[0]",
                                         "settle_time_s",
                                         "final_task_error_m[0]",
                                         "extra.a"};
  CHECK(t.columns ==
        columns);  // `scenario` and `delta` repeat inputs; a null field beside an array goes
  CHECK(csv_text(t) ==
        "case,scenario,delta,status,error,converged,brake_times_s[0],settle_time_s,final_task_"
        "error_m[0],extra.a\n"
        "0,J1,1.0,ok,,true,1.5,2.5,,1\n"
        "1,J1,1.3,failed,\"no \"\"scale\"\", at all\",,,,,\n"
        "2,J1,2.0,ok,,false,,,0.1,\n");
}

TEST_CASE("summary.json: counts, success per axis value, worst cases", "[sweep]") {
  Fixture f;
  const Json s = sweep_summary(f.sw, f.results);
  CHECK(s["cases"] == 3);
  CHECK(s["converged"] == 1);
  CHECK(s["failed"] == 1);
  CHECK(s["success_rate"].get<double>() == Approx(1.0 / 3));
  const Json& rows = s["axes"][0]["success"]["J1"];
  REQUIRE(rows.size() == 3);
  CHECK(rows[1]["value"] == 1.3);
  CHECK(rows[1]["failed"] == 1);
  CHECK(rows[0]["success_rate"] == 1.0);
  // Failed first, then not converged, then the slowest.
  REQUIRE(s["worst"].size() == 3);
  CHECK(s["worst"][0]["case"] == 1);
  CHECK(s["worst"][0]["error"] == "no \"scale\", at all");
  CHECK(s["worst"][1]["case"] == 2);
  CHECK(s["worst"][2]["case"] == 0);
  CHECK(s["worst"][2]["inputs"]["delta"] == 1.0);
}
