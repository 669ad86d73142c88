// The global state table of the U-ARM controller (§6: Chimera's state variable table). Modules
// read the variables they need at the start of each cycle and write theirs at the end.
//
//  - Variables are named and declared once, before the run, with a width (doubles) and exactly
//    one writer: declare() returns the only Writer of that variable (move-only), so "one writer
//    each" is a property of the types, not a convention.
//  - Each variable is a seqlock (seqlock.h): a read is a lock-free consistent snapshot of the
//    whole variable (q and qdot of one encoder cycle together), stamped with the writer's cycle
//    time. Reading and writing allocate nothing and never block.
//
//   rt::StateTable table;
//   auto joint_state = table.declare("joint_state", 2 * n);   // the encoder owns it
//   auto reader = table.reader("joint_state");                 // the arm reads it
//   joint_state.write(t, x);  ...  double stamp = reader.read(y);
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "runtime/hw/seqlock.h"

namespace underact::rt {

class StateTable {
 public:
  static constexpr int kMaxWidth = 32;  ///< doubles per variable
  static constexpr int kMaxVariables = 32;

 private:
  struct Slot {
    std::string name;
    int width = 0;
    hw::Seqlock<kMaxWidth + 1> lock;  // word 0: the stamp (the writer's cycle time, s)
  };

 public:
  /// The one writer of a variable.
  class Writer {
   public:
    Writer() = default;
    Writer(Writer&&) noexcept = default;
    Writer& operator=(Writer&&) noexcept = default;
    Writer(const Writer&) = delete;
    Writer& operator=(const Writer&) = delete;

    /// Publishes x (width() values) stamped with t. Allocates nothing, never blocks.
    void write(double t, const double* x) noexcept;
    int width() const noexcept { return slot_->width; }
    const std::string& name() const noexcept { return slot_->name; }

   private:
    friend class StateTable;
    explicit Writer(Slot* slot) : slot_(slot) {}
    Slot* slot_ = nullptr;
    std::array<double, kMaxWidth + 1> buffer_{};
  };

  /// A reader of a variable (any number of them).
  class Reader {
   public:
    Reader() = default;
    /// Copies a consistent snapshot (width() values) into x; returns its stamp (the writer's
    /// cycle time), or -inf if it was never written. Lock-free, allocates nothing.
    double read(double* x) const noexcept;
    /// The number of writes so far.
    std::uint64_t version() const noexcept;
    int width() const noexcept { return slot_->width; }
    const std::string& name() const noexcept { return slot_->name; }

   private:
    friend class StateTable;
    explicit Reader(const Slot* slot) : slot_(slot) {}
    const Slot* slot_ = nullptr;
  };

  StateTable();
  StateTable(const StateTable&) = delete;
  StateTable& operator=(const StateTable&) = delete;

  /// Declares `name` with `width` doubles and returns its writer. Throws std::invalid_argument
  /// on a repeated name (a second writer), a width outside 1..kMaxWidth or a full table.
  Writer declare(const std::string& name, int width);
  /// A reader of a declared variable; throws std::invalid_argument if there is none.
  Reader reader(const std::string& name) const;
  /// The declared names, in order.
  std::vector<std::string> names() const;

 private:
  std::unique_ptr<std::array<Slot, kMaxVariables>> slots_;  // stable addresses
  int count_ = 0;
};

}  // namespace underact::rt
