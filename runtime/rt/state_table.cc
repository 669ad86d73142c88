#include "runtime/rt/state_table.h"

#include <fmt/format.h>

#include <limits>
#include <stdexcept>

namespace underact::rt {

void StateTable::Writer::write(double t, const double* x) noexcept {
  const int w = slot_->width;
  buffer_[0] = t;
  for (int i = 0; i < w; ++i) buffer_[i + 1] = x[i];
  slot_->lock.store(buffer_.data(), w + 1);
}

double StateTable::Reader::read(double* x) const noexcept {
  std::array<double, kMaxWidth + 1> buffer;
  const int w = slot_->width;
  if (slot_->lock.load(buffer.data(), w + 1) == 0) {
    for (int i = 0; i < w; ++i) x[i] = 0.0;
    return -std::numeric_limits<double>::infinity();
  }
  for (int i = 0; i < w; ++i) x[i] = buffer[i + 1];
  return buffer[0];
}

std::uint64_t StateTable::Reader::version() const noexcept {
  double stamp;
  return slot_->lock.load(&stamp, 1);
}

StateTable::StateTable() : slots_(std::make_unique<std::array<Slot, kMaxVariables>>()) {}

StateTable::Writer StateTable::declare(const std::string& name, int width) {
  if (width < 1 || width > kMaxWidth)
    throw std::invalid_argument(
        fmt::format("state table: '{}' has width {}, not in 1..{}", name, width, kMaxWidth));
  for (int i = 0; i < count_; ++i)
    if ((*slots_)[i].name == name)
      throw std::invalid_argument(
          fmt::format("state table: '{}' is declared twice (one writer per variable)", name));
  if (count_ == kMaxVariables)
    throw std::invalid_argument(fmt::format("state table: full ({} variables)", kMaxVariables));
  Slot& s = (*slots_)[count_++];
  s.name = name;
  s.width = width;
  return Writer(&s);
}

StateTable::Reader StateTable::reader(const std::string& name) const {
  for (int i = 0; i < count_; ++i)
    if ((*slots_)[i].name == name) return Reader(&(*slots_)[i]);
  throw std::invalid_argument(fmt::format("state table: no variable '{}'", name));
}

std::vector<std::string> StateTable::names() const {
  std::vector<std::string> out;
  for (int i = 0; i < count_; ++i) out.push_back((*slots_)[i].name);
  return out;
}

}  // namespace underact::rt
