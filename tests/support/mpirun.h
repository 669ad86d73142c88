// The mpirun command line the MPI tests launch `underact` with.
#pragma once

#include <unistd.h>

#include <string>

#include "tests/support/sanitizers.h"

namespace underact::testing {

/// `mpirun ... -n RANKS ` (with the trailing space): as root mpirun needs --allow-run-as-root;
/// --oversubscribe lets the ranks share one core. Under ASan the ranks do not check leaks:
/// OpenMPI's components leak at MPI_Finalize and are unloaded before the check, so
/// LeakSanitizer can neither name nor suppress them (our own code's leaks are checked by the
/// threaded runs).
inline std::string mpirun(int ranks) {
#if defined(UNDERACT_TEST_ASAN)
  const std::string no_leak_check = "ASAN_OPTIONS=\"$ASAN_OPTIONS:detect_leaks=0\" ";
#else
  const std::string no_leak_check;
#endif
  return no_leak_check + "OMPI_MCA_btl_vader_single_copy_mechanism=none mpirun " +
         std::string(::geteuid() == 0 ? "--allow-run-as-root " : "") + "--oversubscribe -n " +
         std::to_string(ranks) + " ";
}

}  // namespace underact::testing
