find_package(Catch2 2 REQUIRED)
find_package(nlohmann_json REQUIRED)
include(Catch)

add_library(underact_test_main OBJECT test_main.cc)
target_link_libraries(underact_test_main PUBLIC Catch2::Catch2)
# How the test files themselves are compiled (the libraries and kernels under test keep the
# build's flags). Like every target they are compiled in unity batches (UNDERACT_UNITY_BUILD in
# the top-level CMakeLists.txt): each test file is then parsed with Catch2, Eigen and fmt once per
# batch, not once per file. An optimised build compiles them at -O1, a quarter less than -O3 for
# the same results (no -ffast-math, so no floating-point result depends on it); a sanitizer
# build at -O0, a third to a half less than -O1, instrumented as before. Catch2's own runner (test_main.cc) is not underact's code: under
# the sanitizers it is neither instrumented nor optimised (instrumented, it took 2.5 minutes).
set(UNDERACT_TEST_OPT "")
if(UNDERACT_SANITIZE)
  set(UNDERACT_TEST_OPT -O0)
  target_compile_options(underact_test_main PRIVATE -fno-sanitize=all -O0)
elseif(CMAKE_BUILD_TYPE MATCHES "^(Release|RelWithDebInfo|MinSizeRel)$")
  set(UNDERACT_TEST_OPT -O1)
  target_compile_options(underact_test_main PRIVATE -O1)
endif()

# Shared test helpers: random arms, running the programs. The reference peers (MuJoCo and KDL
# chains) are in bench/peers.
# underact_test_process: running programs, temporary folders and files (no underact library);
# underact_test_support: that and every runtime layer.
add_library(underact_test_process STATIC support/run_command.cc)
target_link_libraries(underact_test_process PUBLIC fmt::fmt)
add_library(underact_test_support INTERFACE)
target_link_libraries(underact_test_support INTERFACE underact_test_process underact_runtime)
# Interposes the allocator: link it (as an object) into binaries that count heap calls.
add_library(underact_heap_counter OBJECT support/heap_counter.cc)

# One executable per folder of units; each registers its Catch2 cases with ctest.
function(underact_add_test NAME)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${NAME} ${T_SOURCES} $<TARGET_OBJECTS:underact_test_main>)
  target_link_libraries(${NAME} PRIVATE Catch2::Catch2 ${T_LIBS})
  target_compile_definitions(${NAME} PRIVATE
    UNDERACT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    UNDERACT_BINARY_DIR="${PROJECT_BINARY_DIR}")
  target_compile_options(${NAME} PRIVATE ${UNDERACT_TEST_OPT})
  # Labelled with the executable, so that one can run alone: ctest -L test_rt.
  # -w NoTests: a ctest entry whose filter matches no case fails (a name that ctest would split
  # or truncate, at a ";" or a "]", otherwise passes having run nothing).
  catch_discover_tests(${NAME} EXTRA_ARGS -w NoTests PROPERTIES LABELS ${NAME})
endfunction()

underact_add_test(test_support SOURCES support/heap_counter_test.cc
  $<TARGET_OBJECTS:underact_heap_counter> LIBS Eigen3::Eigen)
underact_add_test(test_description SOURCES description/yaml_node_test.cc description/input_file_test.cc description/robot_spec_test.cc
  description/robot_spec_fuzz_test.cc description/urdf_document_test.cc
  description/urdf_frames_test.cc description/urdf_chain_test.cc description/urdf_actuation_test.cc
  description/urdf_inertia_test.cc description/urdf_overlay_test.cc description/urdf_reader_test.cc
  description/mjcf_test.cc description/structure_hash_test.cc description/rigid_body_test.cc
  description/urdf_spatial_test.cc description/robot_spec_spatial_test.cc
  description/plane_test.cc description/planar_form_test.cc
  LIBS underact_description underact_test_support underact_mujoco)
underact_add_test(test_model
  SOURCES runtime/model/numeric_model_test.cc runtime/model/mujoco_test.cc
          runtime/model/torque_laws_test.cc runtime/model/allocation_test.cc
          runtime/model/coupling_test.cc runtime/model/partition_test.cc
          runtime/model/spatial_model_test.cc runtime/model/linearization_test.cc
          $<TARGET_OBJECTS:underact_heap_counter>
  LIBS underact_test_support underact_peers)
underact_add_test(test_ident
  SOURCES runtime/ident/identification_test.cc runtime/ident/consistent_parameters_test.cc
          runtime/ident/excitation_test.cc runtime/ident/excite_request_test.cc
  LIBS underact_test_support)
underact_add_test(test_cli SOURCES runtime/cli/eval_test.cc runtime/cli/simulate_test.cc
  runtime/cli/sweep_command_test.cc runtime/cli/check_test.cc runtime/cli/export_test.cc
  runtime/cli/uarm_test.cc runtime/cli/linearize_test.cc runtime/cli/score_command_test.cc
  runtime/cli/identify_test.cc runtime/cli/excite_test.cc LIBS underact_test_support underact_peers nlohmann_json::nlohmann_json)
add_dependencies(test_cli underact)
underact_add_test(test_sim
  SOURCES runtime/sim/plant_test.cc runtime/sim/plant_batch_test.cc runtime/sim/scenario_test.cc runtime/sim/scenario_fuzz_test.cc
          runtime/sim/simulation_test.cc runtime/sim/gain_matching_test.cc
          runtime/sim/run_summary_test.cc runtime/sim/diagnosis_test.cc
          runtime/sim/run_metrics_test.cc runtime/sim/spatial_runs_test.cc runtime/sim/lqr_runs_test.cc
          runtime/sim/signal_chain_test.cc
          $<TARGET_OBJECTS:underact_heap_counter>
  LIBS underact_test_support)
underact_add_test(test_rt
  SOURCES runtime/rt/state_table_test.cc runtime/rt/executive_test.cc
          runtime/rt/uarm_experiment_test.cc runtime/rt/experiment_config_fuzz_test.cc
          runtime/rt/safety_gate_test.cc runtime/rt/watchdog_module_test.cc
          runtime/rt/arm_module_test.cc
          runtime/rt/experiment_config_test.cc
          $<TARGET_OBJECTS:underact_heap_counter>
  LIBS underact_test_process underact_rt)  # the rt layer and below only: TSan builds this alone
underact_add_test(test_hw SOURCES runtime/hw/virtual_uarm_test.cc LIBS underact_test_support)
underact_add_test(test_sweep
  SOURCES runtime/sweep/key_path_test.cc runtime/sweep/case_space_test.cc
          runtime/sweep/sweep_file_test.cc runtime/sweep/runner_test.cc runtime/sweep/outputs_test.cc
          runtime/sweep/score_test.cc
  LIBS underact_test_support)
underact_add_test(test_control
  SOURCES runtime/control/references_test.cc runtime/control/vsc_test.cc
          runtime/control/pid_test.cc runtime/control/braking_sequence_test.cc
          runtime/control/joint_controller_test.cc runtime/control/cartesian_controller_test.cc
          runtime/control/controller_factory_test.cc runtime/control/ideal_sliding_test.cc
          runtime/control/orientation_test.cc runtime/control/lqr_test.cc
          runtime/control/lqr_controller_test.cc runtime/control/trajectory_controller_test.cc
          $<TARGET_OBJECTS:underact_heap_counter>
  LIBS underact_runtime)
underact_add_test(test_bench
  SOURCES bench/kdl_chain_test.cc bench/mujoco_step_test.cc bench/mujoco_run_test.cc
  LIBS underact_peers)

# Test robots: generated at build time like robots/, linked into the kernel tests only. A few
# with their derivative kernels (planar, the general geometry, spatial with a prismatic joint;
# docs/generator.md, "Derivative kernels"), the rest without (the derivatives quadruple a large
# arm's compile time); tgeom3 and tspatial3 with their regressor too (docs/identification.md).
file(GLOB _test_specs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/specs/*.yaml)
set(_test_robot_libs "")
foreach(spec IN LISTS _test_specs)
  get_filename_component(name ${spec} NAME_WE)
  if(name MATCHES "^tbaked")
    underact_add_compiled_robot(${name} ${spec} BAKE)
  elseif(name MATCHES "^taba")
    underact_add_compiled_robot(${name} ${spec} FORWARD_DYNAMICS aba)
  elseif(name MATCHES "^(tgeom3|tspatial3)$")
    underact_add_compiled_robot(${name} ${spec} DERIVATIVES REGRESSOR)
  elseif(name MATCHES "^tchain3$")
    underact_add_compiled_robot(${name} ${spec} DERIVATIVES)
  else()
    underact_add_compiled_robot(${name} ${spec})
  endif()
  list(APPEND _test_robot_libs underact_robot_${name})
endforeach()

underact_add_test(test_generated
  SOURCES runtime/model/generated_model_test.cc runtime/model/kernel_registry_test.cc
          runtime/model/derivatives_test.cc runtime/model/regressor_test.cc
          $<TARGET_OBJECTS:underact_heap_counter>
  LIBS underact_test_support underact_peers ${_test_robot_libs})
add_dependencies(test_generated underact-gen)  # random general-geometry arms, generated at run time

underact_add_test(test_generator
  SOURCES generator/derivation_test.cc generator/c_printer_test.cc generator/optimiser_test.cc
          generator/underact_gen_test.cc generator/generate_test.cc generator/torque_laws_test.cc
          generator/emitter_test.cc generator/coupling_warning_test.cc
          generator/kernel_registry_test.cc generator/spatial_derivation_test.cc
          generator/differentiate_test.cc generator/c_writer_test.cc
          generator/sincos_pass_test.cc
  LIBS underact_generator underact_test_support Eigen3::Eigen)
add_dependencies(test_generator underact-gen)

# The generated implementation compiles as C++ too: build the checked-in uarm2.c as C++ (alone,
# so its symbols do not meet the C build's in the runtime).
configure_file(${PROJECT_SOURCE_DIR}/generated/uarm2/uarm2.c ${CMAKE_CURRENT_BINARY_DIR}/uarm2_as_cxx.cc COPYONLY)
underact_add_test(test_generated_cxx SOURCES generated_cxx_test.cc ${CMAKE_CURRENT_BINARY_DIR}/uarm2_as_cxx.cc LIBS "")
target_include_directories(test_generated_cxx PRIVATE ${PROJECT_SOURCE_DIR}/generated/uarm2)

underact_add_test(test_report
  SOURCES runtime/report/reproduce_test.cc runtime/report/markdown_table_test.cc
          runtime/report/gnuplot_test.cc runtime/report/sweep_figures_test.cc
          runtime/report/claims_test.cc runtime/report/animation_test.cc
          runtime/report/identification_figure_test.cc
  LIBS underact_test_support nlohmann_json::nlohmann_json)
add_dependencies(test_report underact)
# The cases that need a whole reproduction (hidden from the discovery above): the program once,
# and the in-process cases together, sharing one reproduction. Costed high, so that ctest starts
# them first rather than last on a fresh build (they are the suite's longest). Under the
# sanitizers only the program runs: the in-process cases run the same code (report::reproduce)
# to check its numbers, which the normal build checks, and took 4 to 8 minutes there.
add_test(NAME "reproduce end to end: summary.json, report.md, the figures, the runs beyond the paper"
  COMMAND test_report "[.reproduce-cli]" -w NoTests)
set_tests_properties(
  "reproduce end to end: summary.json, report.md, the figures, the runs beyond the paper"
  PROPERTIES LABELS "test_report;reproduce" COST 10000)
if(NOT UNDERACT_SANITIZE)
  add_test(NAME "the reproduction in process: the paper's claims, the angle convention, every reading"
    COMMAND test_report "[.reproduction]" -w NoTests)
  set_tests_properties(
    "the reproduction in process: the paper's claims, the angle convention, every reading"
    PROPERTIES LABELS "test_report;reproduce" COST 10000)
endif()

underact_add_test(test_layers SOURCES layers_test.cc LIBS fmt::fmt)
underact_add_test(test_kernel_cache SOURCES runtime/model/kernel_cache_test.cc
  LIBS underact_test_support nlohmann_json::nlohmann_json)
add_dependencies(test_kernel_cache underact underact-gen)
underact_add_test(test_io SOURCES runtime/io/json_test.cc runtime/io/write_file_test.cc
  runtime/io/csv_test.cc
  LIBS underact_io underact_test_process)
underact_add_test(test_coupling
  SOURCES runtime/coupling/coupling_index_test.cc runtime/coupling/coupling_stats_test.cc
          runtime/coupling/torque_authority_test.cc runtime/coupling/base_parameters_test.cc
  LIBS underact_coupling)

# The examples, built against an install of this build (a few minutes: add_subdirectory builds
# underact-gen again). Not in sanitizer builds: their libraries need the sanitizer's runtime to
# link, which a user's project does not have.
if(NOT UNDERACT_SANITIZE)
  add_test(NAME "examples build and run against an install prefix"
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/examples/examples_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
  # Costed high like the reproduction: a fresh build has no timings, and ctest would start this,
  # the suite's longest after those, last (one core idle for its whole length).
  set_tests_properties("examples build and run against an install prefix" PROPERTIES TIMEOUT 900
    COST 5000)
endif()
