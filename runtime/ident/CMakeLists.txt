# ident: identification of an arm from its logs (the regressor's rows, weighted least squares on
# the base parameters, a physically consistent full set) and the exciting runs that feed it
# (docs/identification.md). Above control (an exciting run is tracked by the trajectory
# controller) and beside sim; only the commands (cli) and Python use it.
underact_layer(ident
  SOURCES identification.cc consistent_parameters.cc excitation.cc excite_request.cc
  LAYERS control model coupling io)
if(UNDERACT_FUZZ_COVERAGE)  # a log's reading, for the log fuzzer (fuzz/CMakeLists.txt)
  set_source_files_properties(identification.cc PROPERTIES COMPILE_OPTIONS
                              "${UNDERACT_FUZZ_COVERAGE}")
endif()
