# io: JSON, atomic file writing, CSV, units, running programs. The bottom layer.
underact_layer(io SOURCES json.cc write_file.cc csv.cc process.cc
  LIBS Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json)
if(UNDERACT_FUZZ_COVERAGE)  # the CSV reader, for the log fuzzer (fuzz/CMakeLists.txt)
  set_source_files_properties(csv.cc PROPERTIES COMPILE_OPTIONS "${UNDERACT_FUZZ_COVERAGE}")
endif()
