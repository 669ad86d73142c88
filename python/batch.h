// One state or a batch of states from NumPy: every method of underact.Robot takes its
// arguments as vectors (one state) or as (N, width) arrays (N states), validates their shapes,
// allocates the results and runs a per-state function over them, the GIL released for a batch.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <algorithm>
#include <array>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "runtime/model/kernel_registry.h"

namespace underact::python {

namespace py = pybind11;

/// float64, C order: any array-like NumPy converts (lists, other dtypes) is copied into one.
using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// An argument of a method: its Python name and the number of values per state.
struct Arg {
  std::string_view name;
  py::ssize_t width;
};

/// The inputs of one call, converted and checked: all one state (1-D, `width` values) or all N
/// states (2-D, N x `width`), the same N for every argument. At most kMaxArgs arguments; nothing
/// is allocated but the converted copies NumPy makes of arguments that are not float64 C arrays.
class Inputs {
 public:
  static constexpr std::size_t kMaxArgs = 3;
  /// Throws py::value_error naming the argument for a value NumPy cannot convert to float64, a
  /// wrong width, a mix of 1-D and 2-D arguments, or different N.
  Inputs(std::initializer_list<std::pair<py::handle, Arg>> args);

  bool batched() const { return count_ >= 0; }
  /// N (1 for one state).
  py::ssize_t states() const { return batched() ? count_ : 1; }
  /// Argument i's values of state k.
  const double* at(std::size_t i, py::ssize_t k) const { return data_[i] + k * widths_[i]; }
  std::size_t size() const { return size_; }
  py::ssize_t width(std::size_t i) const { return widths_[i]; }

 private:
  std::size_t size_ = 0;
  std::array<py::object, kMaxArgs> arrays_;  // keep the converted arrays alive
  std::array<const double*, kMaxArgs> data_{};
  std::array<py::ssize_t, kMaxArgs> widths_{};
  py::ssize_t count_ = -1;  // -1: one state
};

/// The results of one call (at most kMaxResults): each has a shape per state, with a leading N
/// for a batch, and optionally a status per state.
class Outputs {
 public:
  static constexpr std::size_t kMaxResults = model::kMaxKernelOutputs;
  /// A result's shape per state: (rows,) or (rows, cols).
  struct Shape {
    py::ssize_t rows, cols = -1;
  };
  Outputs(const Inputs& in, const Shape* shapes, std::size_t count, bool status);
  Outputs(const Inputs& in, std::initializer_list<Shape> shapes, bool status)
      : Outputs(in, shapes.begin(), shapes.size(), status) {}
  Outputs(const Outputs&) = delete;
  Outputs& operator=(const Outputs&) = delete;
  /// Result i's values of state k (row-major).
  double* at(std::size_t i, py::ssize_t k) { return data_[i] + k * sizes_[i]; }
  void set_status(py::ssize_t k, int s) { status_data_[k] = s; }
  /// The statuses from state k on (N of them for a batch); null without a status.
  int* status(py::ssize_t k) { return has_status_ ? status_data_ + k : nullptr; }
  std::size_t size() const { return count_; }
  /// Result i's number of values per state.
  py::ssize_t width(std::size_t i) const { return sizes_[i]; }
  /// One result as an array, several as a tuple; a status (int, or an (N,) int32 array) last.
  py::object result() const;

 private:
  bool batched_;
  std::size_t count_ = 0;
  std::array<py::object, kMaxResults> arrays_;
  std::array<double*, kMaxResults> data_{};
  std::array<py::ssize_t, kMaxResults> sizes_{};
  bool has_status_;
  py::object status_;
  int* status_data_ = nullptr;
  int single_status_ = 0;
};

/// Runs f(k) for every state k of `in` with `mutex` held (the model's workspace is shared); for
/// a batch the GIL is released around the loop, so f must not touch Python objects. The mutex is
/// released before the GIL is taken back.
template <class F>
void for_each_state(const Inputs& in, std::mutex& mutex, F&& f) {
  if (!in.batched()) {
    std::lock_guard<std::mutex> lock(mutex);
    f(py::ssize_t{0});
    return;
  }
  py::gil_scoped_release release;
  std::lock_guard<std::mutex> lock(mutex);
  for (py::ssize_t k = 0, n = in.states(); k < n; ++k) f(k);
}

/// The most states for_each_chunk gives a batched kernel at once: its scratch stays in cache.
inline constexpr py::ssize_t kChunk = 256;

/// For a batch: runs f(count, in, out, status, extra) over chunks of at most kChunk states in
/// the batched kernels' structure-of-arrays layout (docs/abi.md: element i of state k at
/// [i * count + k]), transposing the arguments into scratch before each chunk and the results
/// out of it after; `status` points at the chunk's statuses (null without), `extra` at
/// `extra_width` * kChunk more doubles of scratch, zero until f writes them. `mutex` is held and
/// the GIL released as in for_each_state.
template <class F>
void for_each_chunk(const Inputs& in, Outputs& out, std::mutex& mutex, py::ssize_t extra_width,
                    F&& f) {
  py::ssize_t width = extra_width;
  for (std::size_t i = 0; i < in.size(); ++i) width += in.width(i);
  for (std::size_t i = 0; i < out.size(); ++i) width += out.width(i);
  std::vector<double> scratch(static_cast<std::size_t>(width * kChunk), 0.0);
  py::gil_scoped_release release;
  std::lock_guard<std::mutex> lock(mutex);
  for (py::ssize_t k0 = 0, n = in.states(); k0 < n; k0 += kChunk) {
    const py::ssize_t count = std::min(kChunk, n - k0);
    std::array<const double*, Inputs::kMaxArgs> args{};
    std::array<double*, Outputs::kMaxResults> results{};
    double* region = scratch.data();  // each region at a fixed place, kChunk states wide
    for (std::size_t i = 0; i < in.size(); ++i) {
      for (py::ssize_t k = 0; k < count; ++k) {
        const double* x = in.at(i, k0 + k);
        for (py::ssize_t j = 0; j < in.width(i); ++j) region[j * count + k] = x[j];
      }
      args[i] = region;
      region += in.width(i) * kChunk;
    }
    for (std::size_t i = 0; i < out.size(); ++i) {
      results[i] = region;
      region += out.width(i) * kChunk;
    }
    f(static_cast<int>(count), args.data(), results.data(), out.status(k0), region);
    for (std::size_t i = 0; i < out.size(); ++i)
      for (py::ssize_t k = 0; k < count; ++k) {
        double* y = out.at(i, k0 + k);
        for (py::ssize_t j = 0; j < out.width(i); ++j) y[j] = results[i][j * count + k];
      }
  }
}

}  // namespace underact::python
