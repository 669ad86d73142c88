#include "runtime/rt/logger_module.h"

#include <iterator>

namespace underact::rt {

LoggerModule::LoggerModule(LogRing& ring, std::FILE* file, const std::vector<std::string>& columns)
    : ring_(ring), file_(file) {
  std::string header;
  for (std::size_t c = 0; c < columns.size(); ++c) header += (c ? "," : "") + columns[c];
  header += '\n';
  ok_ = std::fwrite(header.data(), 1, header.size(), file_) == header.size();
  buf_.reserve(1 << 16);
}

void LoggerModule::cycle(double) noexcept {
  try {
    while (ring_.pop(record_)) {
      buf_.clear();
      for (int c = 0; c < record_.count; ++c)
        fmt::format_to(std::back_inserter(buf_), "{}{:.17g}", c ? "," : "", record_.value[c]);
      buf_.push_back('\n');
      ok_ = ok_ && std::fwrite(buf_.data(), 1, buf_.size(), file_) == buf_.size();
      ++rows_;
    }
  } catch (...) {
    ok_ = false;
  }
}

bool LoggerModule::flush() noexcept {
  cycle(0.0);
  return ok_ && std::fflush(file_) == 0;
}

}  // namespace underact::rt
