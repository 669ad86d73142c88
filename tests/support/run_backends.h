// The backends a test of whole simulation runs checks: the generated kernels and the numeric
// model in the normal build; under the sanitizers the generated ones only (their -O1 builds run
// the numeric model some 60 times slower, and its memory use is tested by its own units there).
#pragma once

#include <vector>

#include "runtime/model/arm_model.h"
#include "tests/support/sanitizers.h"

namespace underact::testing {

inline std::vector<model::Backend> whole_run_backends() {
#if defined(UNDERACT_TEST_ASAN) || defined(UNDERACT_TEST_TSAN)
  return {model::Backend::generated};
#else
  return {model::Backend::generated, model::Backend::numeric};
#endif
}

}  // namespace underact::testing
