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
  const char* first = nullptr;  // the argument that fixed one state or N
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
    if (!first) {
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
    data_.push_back(a.data());
    widths_.push_back(arg.width);
    arrays_.push_back(std::move(a));
  }
}

Outputs::Outputs(const Inputs& in, std::vector<std::vector<py::ssize_t>> shapes, bool status)
    : batched_(in.batched()), has_status_(status) {
  for (std::vector<py::ssize_t>& shape : shapes) {
    py::ssize_t size = 1;
    for (py::ssize_t d : shape) size *= d;
    if (batched_) shape.insert(shape.begin(), in.states());
    arrays_.emplace_back(shape);
    data_.push_back(arrays_.back().mutable_data());
    sizes_.push_back(size);
  }
  if (status && batched_) {
    status_ = py::array_t<int>(in.states());
    status_data_ = status_.mutable_data();
  } else {
    status_data_ = &single_status_;
  }
}

py::object Outputs::result() const {
  if (arrays_.size() == 1 && !has_status_) return arrays_[0];
  py::tuple t(arrays_.size() + (has_status_ ? 1 : 0));
  for (std::size_t i = 0; i < arrays_.size(); ++i) t[i] = arrays_[i];
  if (has_status_) t[arrays_.size()] = batched_ ? py::object(status_) : py::int_(single_status_);
  return t;
}

}  // namespace underact::python
