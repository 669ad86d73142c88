// The generator against the kernel registry (runtime/model/kernel_registry.h): every entry is
// derived, in the registry's order and with its arrays and status; every entry has its wrappers
// and its pointers in NAME_table.c (NULL for the Cartesian law's where the arm has none); a
// derivation that differs from its entry is refused.
#include "runtime/model/kernel_registry.h"

#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "description/robot_spec.h"
#include "generator/emitter.h"
#include "generator/kernels.h"
#include "generator/symbols.h"

using namespace underact;
using namespace underact::gen;

namespace {

bool contains(const std::string& text, const std::string& piece) {
  return text.find(piece) != std::string::npos;
}

int occurrences(const std::string& text, const std::string& piece) {
  int n = 0;
  for (std::size_t at = text.find(piece); at != std::string::npos; at = text.find(piece, at + 1))
    ++n;
  return n;
}

}  // namespace

TEST_CASE("derive_kernels gives the registry's kernels in its order, with its arrays",
          "[generator][registry]") {
  // uarm2 has the Cartesian law, tchain4 (n = 4) not; uarm2 with the derivatives, tchain4
  // without.
  for (const char* file : {"/robots/uarm2.yaml", "/tests/specs/tchain4.yaml"}) {
    const auto spec = description::load_robot_spec(std::string(UNDERACT_SOURCE_DIR) + file);
    const ModelSymbols sym = make_symbols(spec, false);
    const bool derivatives = spec.has_cartesian(), regressor = derivatives;
    const std::vector<Kernel> ks =
        derive_kernels(spec, sym, ForwardDynamics::ldlt, derivatives, regressor);
    CHECK_NOTHROW(check_against_registry(spec, ks, derivatives, regressor));
    // The derivatives and the regressor are the registry's last three: without them expected,
    // with them extra.
    CHECK_THROWS_AS(check_against_registry(spec, ks, !derivatives, regressor), std::logic_error);
    CHECK_THROWS_AS(check_against_registry(spec, ks, derivatives, !regressor), std::logic_error);
    std::vector<std::string> expected;
    for (const model::KernelInfo& e : model::kKernels)
      if (model::kernel_available(e, spec.spatial, spec.has_cartesian(), derivatives, regressor))
        expected.push_back(e.name);
    std::vector<std::string> names;
    for (const Kernel& k : ks) names.push_back(k.name);
    CHECK(names == expected);
    for (const Kernel& k : ks) CHECK(has_batch_form(k) == registry_entry(k.name)->batch);

    std::vector<Kernel> wrong = ks;  // an input renamed
    wrong[0].inputs[0].name = "theta";
    CHECK_THROWS_WITH(check_against_registry(spec, wrong, derivatives, regressor),
                      Catch::Contains("mass_matrix: derived with inputs 'theta'"));
    wrong = ks;  // a status gained
    wrong.front().returns_status = true;
    CHECK_THROWS_AS(check_against_registry(spec, wrong, derivatives, regressor), std::logic_error);
    wrong = ks;  // a registry kernel without its derivation
    wrong.erase(wrong.begin() + 1);
    CHECK_THROWS_WITH(check_against_registry(spec, wrong, derivatives, regressor),
                      Catch::Contains("kernel bias of the registry"));
    wrong = ks;  // a derivation the registry does not have
    wrong.push_back(ks[0]);
    wrong.back().name = "extra";
    CHECK_THROWS_WITH(check_against_registry(spec, wrong, derivatives, regressor),
                      Catch::Contains("extra: derived, not in the registry"));
  }
}

TEST_CASE("every registry kernel has its wrappers and pointers in NAME_table.c",
          "[generator][registry]") {
  for (bool spatial : {false, true})
    for (bool cartesian : {true, false})
      for (bool derivatives : {true, false}) {
        const bool regressor = !derivatives;  // each with and without
        const TableEntries t = table_entries("arm", spatial, cartesian, derivatives, regressor);
        int pointers = 0, missing = 0;
        for (const model::KernelInfo& e : model::kKernels) {
          const bool present =
              model::kernel_available(e, spatial, cartesian, derivatives, regressor);
          INFO(e.name << (spatial ? " spatial" : " planar") << (cartesian ? " with" : " without")
                      << " the Cartesian law" << (derivatives ? ", with" : ", without")
                      << " the derivatives");
          CHECK(occurrences(t.wrappers, std::string(" w_") + e.name + "(") == (present ? 1 : 0));
          CHECK(contains(t.wrappers, std::string("arm_") + e.name + "((const P*)p, ") == present);
          CHECK(contains(t.pointers, std::string("    w_") + e.name + ",") == present);
          CHECK(occurrences(t.wrappers, std::string(" w_") + e.name + "_batch(") ==
                (present && e.batch ? 1 : 0));
          CHECK(contains(t.pointers, std::string("    w_") + e.name + "_batch,") ==
                (present && e.batch));
          pointers += e.batch ? 2 : 1;
          missing += present ? 0 : e.batch ? 2 : 1;
        }
        // One pointer line per kernel and batched form, NULL where the arm does not have it:
        // the Cartesian law's two without it, tip_rotation on a planar arm, the derivatives' four
        // without them, the regressor's one without it.
        CHECK(occurrences(t.pointers, "    w_") + occurrences(t.pointers, "    NULL,") == pointers);
        CHECK(occurrences(t.pointers, "    NULL,") == missing);
        CHECK(missing == (cartesian ? 0 : 2) + (spatial ? 0 : 1) + (derivatives ? 0 : 4) +
                             (regressor ? 0 : 1));
        CHECK(!contains(t.wrappers, "{{name}}"));
      }
}
