# rt: the real-time controller (state table, executive, modules, safety gate, experiments).
underact_layer(rt
  SOURCES state_table.cc rt_privileges.cc timing_stats.cc executive.cc safety_gate.cc
          encoder_module.cc arm_module.cc actuator_module.cc watchdog_module.cc
          logger_module.cc experiment_config.cc uarm_experiment.cc
  LAYERS hw sim io
  LIBS Threads::Threads)
if(UNDERACT_FUZZ_COVERAGE)  # the experiment loader, for the fuzzers (CMakeLists.txt)
  set_source_files_properties(experiment_config.cc PROPERTIES COMPILE_OPTIONS
                              "${UNDERACT_FUZZ_COVERAGE}")
endif()
