// The ranks of an MPI job as a sweep Transport (runner.h): `mpirun -n N underact sweep …` splits
// the cases across the ranks, rank 0 gathers their results and writes the outputs. Built when
// CMake finds MPI (UNDERACT_HAVE_MPI); otherwise start_mpi() returns null and a sweep runs in
// one process.
#pragma once

#include <memory>

#include "runtime/sweep/runner.h"

namespace underact::sweep {

/// True when an MPI launcher started this process (mpirun, srun: its environment says so).
bool launched_by_mpi();

/// Initialises MPI (once per process; finalised when the returned object goes) and returns the
/// world's ranks; null when underact was built without MPI.
std::unique_ptr<Transport> start_mpi();

/// Ends every rank of the job with `code` (a failure on one rank would leave the others waiting).
[[noreturn]] void abort_mpi(int code);

/// The ranks of the job on this machine (for the default thread count), 1 outside MPI.
int local_ranks();

}  // namespace underact::sweep
