// The whole pipeline on random valid specs: every one generates, with every kernel of the ABI,
// and the text is the same twice.
#include "generator/generate.h"

#include <catch2/catch.hpp>

#include "description/structure_hash.h"
#include "tests/support/random_spec.h"

TEST_CASE("random valid specs generate, n = 2..8, varied passive sets", "[generator]") {
  underact::testing::RandomArm rnd(51);
  for (int k = 0; k < 28; ++k) {
    const int n = 2 + k % 7;
    const auto spec = underact::testing::random_spec(rnd, n, 0);
    INFO("n = " << n << ", p = " << spec.passive_count());
    const auto g = underact::gen::generate(spec);
    REQUIRE(g.files.size() == 3);  // NAME.h, NAME.c, NAME_table.c
    CHECK(g.files[2].name == spec.name + "_table.c");
    CHECK(g.files[2].text.find("const underact_kernel_table " + spec.name + "_kernel_table = {") !=
          std::string::npos);
    CHECK(g.files[2].text.find('"' + underact::description::structure_hash(spec) + '"') !=
          std::string::npos);
    for (const char* kernel : {"_mass_matrix(", "_bias(", "_dynamics(", "_forward_dynamics(",
                               "_braked_forward_dynamics(", "_tip(", "_jacobian(",
                               "_jacobian_dot_qd(", "_joint_torque(", "_braked_torque("})
      CHECK(g.files[0].text.find(spec.name + kernel) != std::string::npos);
    CHECK((g.files[0].text.find(spec.name + "_cartesian_torque(") != std::string::npos) ==
          (n <= 3));
    CHECK(underact::gen::generate(spec).files[1].text == g.files[1].text);
  }
}
