# Google Benchmark programs: built by the normal build, never run by ctest (no
# timing assertions anywhere). The peers they time are in bench/peers (added from the top).
find_package(benchmark REQUIRED)

add_library(underact_bench_support STATIC bench_robots.cc)
target_link_libraries(underact_bench_support PUBLIC underact_runtime benchmark::benchmark)
# The robots are read from the source tree, so the programs run from any folder.
target_compile_definitions(underact_bench_support PRIVATE
  UNDERACT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The 7-link chain is generated for the benchmarks only (robots/ ones come with the runtime),
# with its regressor (regressor_bench);
# chain7aba is the same chain with its forward dynamics forced to articulated bodies (LDL^T is
# the one chosen for it). chain7 carries its derivative kernels (derivatives_bench) and its
# regressor (regressor_bench).
underact_add_compiled_robot(chain7 ${CMAKE_CURRENT_SOURCE_DIR}/chain7.yaml DERIVATIVES REGRESSOR)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/chain7.yaml _chain7)
string(REPLACE "name: chain7" "name: chain7aba" _chain7aba "${_chain7}")
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/chain7aba.yaml CONTENT "${_chain7aba}" @ONLY)
underact_add_compiled_robot(chain7aba ${CMAKE_CURRENT_BINARY_DIR}/chain7aba.yaml FORWARD_DYNAMICS aba)

foreach(program dynamics_bench step_bench torque_law_bench forward_dynamics_bench)
  add_executable(${program} ${program}.cc)
  target_link_libraries(${program} PRIVATE underact_bench_support underact_peers)
endforeach()
target_link_libraries(dynamics_bench PRIVATE underact_robot_chain7 underact_robot_uarm2 underact_robot_arm3
                      underact_robot_iiwa7)
target_include_directories(dynamics_bench PRIVATE ${PROJECT_BINARY_DIR}/generated/chain7
                           ${PROJECT_BINARY_DIR}/generated/uarm2 ${PROJECT_BINARY_DIR}/generated/arm3
                           ${PROJECT_BINARY_DIR}/generated/iiwa7)
target_link_libraries(step_bench PRIVATE underact_robot_chain7 underact_robot_chain7aba)
target_link_libraries(torque_law_bench PRIVATE underact_robot_chain7)
target_link_libraries(forward_dynamics_bench PRIVATE underact_robot_chain7
                      underact_robot_chain7aba)
target_compile_definitions(step_bench PRIVATE UNDERACT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The regressor beside the inverse dynamics, and identification's cost.
add_executable(regressor_bench regressor_bench.cc)
target_link_libraries(regressor_bench PRIVATE underact_bench_support underact_robot_chain7)

# underact sweep's cases per second on 1 and 2 threads, and its overhead per case.
add_executable(sweep_bench sweep_bench.cc)
target_link_libraries(sweep_bench PRIVATE underact_bench_support)
target_compile_definitions(sweep_bench PRIVATE UNDERACT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Kernels loaded at run time against compiled-in ones (needs underact-gen and a C compiler).
add_executable(loaded_kernels_bench loaded_kernels_bench.cc)
target_link_libraries(loaded_kernels_bench PRIVATE underact_bench_support underact_robot_chain7)
add_dependencies(loaded_kernels_bench underact-gen)

# The forward dynamics' derivatives against finite differences and MuJoCo's mjd_transitionFD;
# iiwa7's kernels with derivatives are built at start-up (underact-gen --shared --derivatives).
add_executable(derivatives_bench derivatives_bench.cc)
target_link_libraries(derivatives_bench PRIVATE underact_bench_support underact_peers
                      underact_robot_chain7)
add_dependencies(derivatives_bench underact-gen)

# Generation speed and operation counts (links the generator, so GiNaC).
add_executable(generate_bench generate_bench.cc)
target_link_libraries(generate_bench PRIVATE underact_generator benchmark::benchmark)
