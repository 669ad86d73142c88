#include "python/batch.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace underact::python {

namespace {

std::string shape_text(const py::array& a) {
  std::vector<py::ssize_t> dims(a.shape(), a.shape() + a.ndim());
  return dims.size() == 1 ? fmt::format("({},)", dims[0])
                          : fmt::format("({})", fmt::join(dims, ", "));
}

}  // namespace

Inputs::Inputs(std::initializer_list<std::pair<py::handle, Arg>> args) {
  std::string_view first;  // the argument that fixed one state or N
  std::size_t i = 0;
  for (const auto& [value, arg] : args) {
    Array a = Array::ensure(value);
    if (!a)
      throw py::value_error(
          fmt::format("{}: expected an array of numbers, got a {}", arg.name,
                      py::str(py::type::handle_of(value).attr("__name__")).cast<std::string>()));
    if ((a.ndim() != 1 && a.ndim() != 2) || a.shape(a.ndim() - 1) != arg.width)
      throw py::value_error(fmt::format("{}: expected shape ({},) or (N, {}), got {}", arg.name,
                                        arg.width, arg.width, shape_text(a)));
    const py::ssize_t count = a.ndim() == 2 ? a.shape(0) : -1;
    if (first.empty()) {
      first = arg.name;
      count_ = count;
    } else if ((count < 0) != (count_ < 0)) {
      throw py::value_error(fmt::format("{}: {} while {} {}: give one state or N states for all",
                                        arg.name, count < 0 ? "is one state" : "is a batch", first,
                                        count_ < 0 ? "is one state" : "is a batch"));
    } else if (count != count_) {
      throw py::value_error(
          fmt::format("{}: has {} states, {} has {}", arg.name, count, first, count_));
    }
    data_[i] = a.data();
    widths_[i] = arg.width;
    arrays_[i++] = std::move(a);
  }
  size_ = i;
}

Outputs::Outputs(const Inputs& in, const Shape* shapes, std::size_t count, bool status)
    : batched_(in.batched()), has_status_(status) {
  for (std::size_t i = 0; i < count; ++i) {
    const Shape& s = shapes[i];
    std::vector<py::ssize_t> shape;
    if (batched_) shape.push_back(in.states());
    shape.push_back(s.rows);
    if (s.cols >= 0) shape.push_back(s.cols);
    py::array_t<double> a(std::move(shape));
    data_[count_] = a.mutable_data();
    sizes_[count_] = s.rows * (s.cols >= 0 ? s.cols : 1);
    arrays_[count_++] = std::move(a);
  }
  if (status && batched_) {
    py::array_t<int> a(in.states());
    status_data_ = a.mutable_data();
    status_ = std::move(a);
  } else {
    status_data_ = &single_status_;
  }
}

py::object Outputs::result() const {
  if (count_ == 1 && !has_status_) return arrays_[0];
  py::tuple t(count_ + (has_status_ ? 1 : 0));
  for (std::size_t i = 0; i < count_; ++i) t[i] = arrays_[i];
  if (has_status_) t[count_] = batched_ ? status_ : py::int_(single_status_);
  return t;
}

}  // namespace underact::python
