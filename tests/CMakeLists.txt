find_package(Catch2 2 REQUIRED)
find_package(nlohmann_json REQUIRED)
# MuJoCo, the independent multibody engine of the cross-checks. Debian's mujocoConfig.cmake
# names an include folder (libqhull_r) that the package does not install, so find it by hand.
find_library(MUJOCO_LIBRARY mujoco REQUIRED)
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
add_library(underact_mujoco INTERFACE)
target_link_libraries(underact_mujoco INTERFACE ${MUJOCO_LIBRARY})
target_include_directories(underact_mujoco SYSTEM INTERFACE ${MUJOCO_INCLUDE_DIR})
include(Catch)

add_library(underact_test_main OBJECT test_main.cc)
target_link_libraries(underact_test_main PUBLIC Catch2::Catch2)

# Shared test helpers: random arms, MuJoCo chains, running the programs.
add_library(underact_test_support STATIC support/mujoco_chain.cc support/run_command.cc)
# Interposes the allocator: link it (as an object) into binaries that count heap calls.
add_library(underact_heap_counter OBJECT support/heap_counter.cc)
target_link_libraries(underact_test_support PUBLIC underact_runtime underact_mujoco fmt::fmt)

# One executable per folder of units; each registers its Catch2 cases with ctest.
function(underact_add_test NAME)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${NAME} ${T_SOURCES} $<TARGET_OBJECTS:underact_test_main>)
  target_link_libraries(${NAME} PRIVATE Catch2::Catch2 ${T_LIBS})
  target_compile_definitions(${NAME} PRIVATE
    UNDERACT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    UNDERACT_BINARY_DIR="${PROJECT_BINARY_DIR}")
  catch_discover_tests(${NAME})
endfunction()

underact_add_test(test_support SOURCES support/heap_counter_test.cc
  $<TARGET_OBJECTS:underact_heap_counter> LIBS Eigen3::Eigen)
underact_add_test(test_spec SOURCES spec/robot_spec_test.cc spec/robot_spec_fuzz_test.cc LIBS underact_spec)
underact_add_test(test_model
  SOURCES runtime/model/numeric_model_test.cc runtime/model/mujoco_test.cc
          runtime/model/torque_laws_test.cc runtime/model/allocation_test.cc
          $<TARGET_OBJECTS:underact_heap_counter>
  LIBS underact_test_support)
underact_add_test(test_cli SOURCES runtime/cli/eval_test.cc runtime/cli/simulate_test.cc LIBS underact_test_support nlohmann_json::nlohmann_json)
add_dependencies(test_cli underact)
underact_add_test(test_sim
  SOURCES runtime/sim/plant_test.cc runtime/sim/scenario_test.cc runtime/sim/scenario_fuzz_test.cc
          runtime/sim/simulation_test.cc
          $<TARGET_OBJECTS:underact_heap_counter>
  LIBS underact_test_support)
underact_add_test(test_control
  SOURCES runtime/control/references_test.cc runtime/control/vsc_test.cc
  LIBS underact_runtime)
