// Kernels generated and compiled at run time (runtime/model/kernel_cache.h) for the tests'
// random arms, shared by the generated-kernel tests.
#pragma once

#include <fmt/format.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <initializer_list>
#include <memory>
#include <string>
#include <vector>

#include "description/robot_spec.h"
#include "runtime/model/kernel_cache.h"
#include "runtime/model/kernel_table.h"
#include "tests/support/run_command.h"

namespace underact::testing {

/// A robot's kernel table and spec; `owner` keeps run-time generated kernels loaded.
struct TestRobot {
  const model::KernelTable* table;
  description::RobotSpec spec;
  std::shared_ptr<const model::LoadedKernels> owner = nullptr;
};

/// Random arms make(n) for each n of `sizes`, named PREFIX + n and written as yaml(spec), their
/// kernels generated at run time (with the derivative kernels where `derivatives`), once per
/// build of underact-gen: the cache folder is named after its modification time, so the test
/// cases (each its own process under ctest) share the objects, and a rebuilt generator makes
/// new ones. is_kind(spec) must hold of each as loaded back.
template <class Make, class Yaml, class IsKind>
std::vector<TestRobot> generated_at_run_time(const std::string& prefix,
                                             std::initializer_list<int> sizes, Make make, Yaml yaml,
                                             IsKind is_kind, bool derivatives = false) {
  const std::string gen = UNDERACT_BINARY_DIR "/generator/underact-gen";
  const auto stamp = std::filesystem::last_write_time(gen).time_since_epoch().count();
  model::KernelOptions options;
  options.generate = true;
  options.cache_dir = fmt::format("{}/tests/{}-kernels-{}", UNDERACT_BINARY_DIR, prefix, stamp);
  options.derivatives = derivatives;
  model::set_kernel_options(options);
  std::vector<TestRobot> out;
  const std::string dir = temp_dir();
  for (int n : sizes) {
    description::RobotSpec s = make(n);
    s.name = fmt::format("{}{}", prefix, n);
    const std::string file = fmt::format("{}/{}.yaml", dir, s.name);
    write_file(file, yaml(s));
    const auto spec = description::load_robot_spec(file);
    REQUIRE(is_kind(spec));
    auto k = model::cached_kernels(spec);
    out.push_back({&k->table(), spec, k});
  }
  model::set_kernel_options({});
  return out;
}

}  // namespace underact::testing
