# sim: the plant, scenarios, the simulation loop, run summaries, their diagnosis and
# the metrics kept while a run goes, gain matching.
underact_layer(sim
  SOURCES plant.cc plant_batch.cc yaml_values.cc scenario.cc run_summary.cc diagnosis.cc
          run_metrics.cc log_columns.cc signal_chain.cc simulation.cc gain_matching.cc
  LAYERS control io)
if(UNDERACT_FUZZ_COVERAGE)  # the scenario loader, for the fuzzers (CMakeLists.txt)
  set_source_files_properties(yaml_values.cc scenario.cc PROPERTIES COMPILE_OPTIONS
                              "${UNDERACT_FUZZ_COVERAGE}")
endif()
