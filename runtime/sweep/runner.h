// Running a sweep's cases: in parallel on TBB's thread pool, split across the ranks of an MPI
// job (transport.h), each finished case appended to a journal in the output folder in blocks
// (flushed and fsync'ed), so that a killed sweep resumes where it stopped (`--resume`). The
// results are kept in case order, whatever ran them, so the outputs (outputs.h) are byte for
// byte the same for any thread count, rank count, order or interruption.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "runtime/io/json.h"
#include "runtime/sweep/sweep_file.h"

namespace underact::sweep {

/// One case's outcome: its summary.json object (sim::to_json), or the message of a run-time
/// failure (a PID gain matching that finds no scale, say).
struct CaseResult {
  bool done = false;  ///< run (here or in a resumed journal)
  bool ok = false;    ///< false: failed at run time, `error` says why
  std::string error;
  io::Json summary;
};

/// Runs case `index` of `sweep`. A run-time failure is returned, not thrown; a scenario that the
/// sweep's checks let through cannot fail to build (check_cases).
CaseResult run_case(const Sweep& sweep, long index);

/// The journal line of a result: `{"case": I, "ok": true, "summary": {...}}` or
/// `{"case": I, "ok": false, "error": "..."}`, without the newline.
std::string journal_line(long index, const CaseResult& result);

/// How the ranks of a job talk (mpi_transport.h); a single process has none.
class Transport {
 public:
  virtual ~Transport() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  /// Every rank's `text`, concatenated in rank order, at rank 0 (other ranks get "").
  virtual std::string gather(const std::string& text) = 0;
  /// Whether every rank passed `ok` (all ranks call it).
  virtual bool all(bool ok) = 0;
};

struct RunOptions {
  int threads = 0;                    ///< 0: every core (TBB's default), else that many
  std::filesystem::path journal_dir;  ///< where the journal goes; empty: no journal
  bool resume = false;                ///< skip the cases the journal in journal_dir has
  int journal_block = 64;             ///< cases per journal block (also flushed every second)
  Transport* transport = nullptr;     ///< MPI ranks, or null: this process alone
};

struct SweepRun {
  std::vector<CaseResult> results;  ///< by case index (at rank 0; other ranks: empty)
  long resumed = 0;                 ///< cases read back from the journal
  long ran = 0;                     ///< cases run now (by all ranks)
};

/// Runs every case not in the journal (all of them without `resume`, the journal being started
/// afresh). Throws description::SpecError for a journal that is not this sweep's or is damaged
/// before its last line (a torn last line, from a kill, is dropped), std::runtime_error when the
/// journal cannot be written.
SweepRun run_sweep(const Sweep& sweep, const RunOptions& options);

/// The journal files of rank `rank` in `dir`: journal.jsonl for rank 0, journal.rank-K.jsonl.
std::filesystem::path journal_path(const std::filesystem::path& dir, int rank);

}  // namespace underact::sweep
