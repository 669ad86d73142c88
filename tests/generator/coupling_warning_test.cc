// underact-gen's weak-coupling warning: its index from the generator's own M (the recursive
// mass matrix evaluated numerically) equals the runtime's check on the same samples; it warns
// on a passive link balanced on its joint and not on the paper's arms, and the program still
// writes the kernels and exits 0.
#include "generator/coupling_warning.h"

#include <catch2/catch.hpp>
#include <filesystem>

#include "runtime/model/coupling.h"
#include "tests/support/run_command.h"

using namespace underact;
using underact::testing::run_command;
using underact::testing::temp_dir;
using underact::testing::write_file;

namespace {
const std::string kBalanced = R"(name: balanced
joints:
  - {name: a, actuated: true, link: {mass: 1.0, inertia: 0.03, length: 0.3, com: 0.15}}
  - {name: p, actuated: false, link: {mass: 0.5, inertia: 1.0e-6, length: 0.2, com: 0.0}}
)";
}  // namespace

TEST_CASE("the generator's coupling index equals the runtime check's", "[generator][coupling]") {
  for (const char* file :
       {"/examples/common/myarm.yaml", "/robots/arm3.yaml", "/robots/uarm2.yaml"}) {
    const auto spec = description::load_robot_spec(std::string(UNDERACT_SOURCE_DIR) + file);
    const coupling::CouplingStats g = gen::spec_coupling(spec);
    const coupling::CouplingStats m =
        model::joint_coupling(spec, model::Params::from_spec(spec), spec.driving_joints());
    CHECK(g.samples == m.samples);
    CHECK(g.min == Approx(m.min).epsilon(1e-12));
    CHECK(g.p5 == Approx(m.p5).epsilon(1e-12));
    CHECK(g.median == Approx(m.median).epsilon(1e-12));
    CHECK(g.near_singular == m.near_singular);
  }
}

TEST_CASE("underact-gen warns on a weakly coupled q_c, and still generates",
          "[generator][coupling]") {
  const auto spec = description::parse_robot_spec(kBalanced, "balanced.yaml");
  const auto w = gen::weak_coupling_warning(spec);
  REQUIRE(w);
  CHECK(w->rfind("balanced.yaml: warning: q_c = (p) is weakly coupled: ", 0) == 0);
  CHECK(w->find("see `underact check balanced.yaml`") != std::string::npos);
  for (const char* file : {"/robots/uarm2.yaml", "/robots/arm3.yaml"})
    CHECK(!gen::weak_coupling_warning(
        description::load_robot_spec(std::string(UNDERACT_SOURCE_DIR) + file)));

  const std::string dir = temp_dir();
  write_file(dir + "/balanced.yaml", kBalanced);
  const auto r = run_command(underact::testing::kGeneratorProgram + " " + dir +
                             "/balanced.yaml -o " + dir + "/out");
  CHECK(r.exit_code == 0);
  CHECK(r.err.find(dir + "/balanced.yaml: warning: q_c = (p) is weakly coupled") == 0);
  CHECK(std::filesystem::exists(dir + "/out/balanced.c"));
}
