# io: JSON, atomic file writing, CSV, units, running programs. The bottom layer.
underact_layer(io SOURCES json.cc write_file.cc csv.cc process.cc
  LIBS Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json)
