# The runtime: no GiNaC here (design §1).
add_library(underact_runtime STATIC
  model/params.cc
  model/numeric_model.cc
  model/partition.cc
  model/torque_laws.cc
  model/arm_model.cc
  model/generated_model.cc
  model/compiled_robots.cc
  report/json.cc
  report/write_file.cc
  report/markdown_table.cc
  report/gnuplot.cc
  report/reproduction.cc
  report/claims.cc
  report/figures.cc
  report/report_markdown.cc
  control/references.cc
  control/vsc.cc
  control/pid.cc
  control/braking_sequence.cc
  control/joint_controller.cc
  control/cartesian_controller.cc
  sim/plant.cc
  sim/scenario.cc
  sim/simulation.cc
  sim/gain_matching.cc
  cli/cli_error.cc
  cli/out_dir.cc
  cli/eval_command.cc
  cli/simulate_command.cc
  cli/reproduce_command.cc
  cli/uarm_command.cc
  rt/state_table.cc
  rt/rt_privileges.cc
  rt/timing_stats.cc
  rt/executive.cc
  rt/safety_gate.cc
  rt/encoder_module.cc
  rt/arm_module.cc
  rt/actuator_module.cc
  rt/watchdog_module.cc
  rt/logger_module.cc
  rt/experiment_config.cc
  rt/uarm_experiment.cc
  hw/virtual_uarm.cc
)
find_package(Threads REQUIRED)
target_link_libraries(underact_runtime PUBLIC underact_spec Eigen3::Eigen fmt::fmt Threads::Threads)
set_source_files_properties(cli/uarm_command.cc PROPERTIES
  COMPILE_DEFINITIONS UNDERACT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The robots of robots/ are compiled in: a kernel table each, listed for the registry.
get_property(_robots GLOBAL PROPERTY UNDERACT_ROBOTS)
set(_inc "")
foreach(robot IN LISTS _robots)
  string(APPEND _inc "UNDERACT_ROBOT(${robot})\n")
  target_link_libraries(underact_runtime PUBLIC underact_robot_${robot})
endforeach()
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/compiled_robots.inc CONTENT "${_inc}")
target_include_directories(underact_runtime PRIVATE ${CMAKE_CURRENT_BINARY_DIR})

add_executable(underact cli/main.cc)
target_link_libraries(underact PRIVATE underact_runtime CLI11::CLI11)
# `underact reproduce` finds the scenarios in the source tree unless --scenarios says otherwise.
target_compile_definitions(underact PRIVATE UNDERACT_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/scenarios")
