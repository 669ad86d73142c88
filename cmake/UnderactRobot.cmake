# underact_add_robot(NAME SPEC [BAKE])
#
# Runs underact-gen on SPEC at build time into ${PROJECT_BINARY_DIR}/generated/NAME/ and makes
# the static library `underact_robot_NAME`: the generated C kernels (NAME.h, NAME.c) plus the
# runtime's kernel table for them (NAME_table.cc, from cmake/kernel_table.cc.in). NAME must be
# the spec's `name` (the C prefix of the generated code). Every robot added is recorded in the
# global property UNDERACT_ROBOTS.
function(underact_add_robot NAME SPEC)
  cmake_parse_arguments(R "BAKE" "" "" ${ARGN})
  get_filename_component(spec_abs "${SPEC}" ABSOLUTE)
  set(out "${PROJECT_BINARY_DIR}/generated/${NAME}")
  set(bake_flag "")
  if(R_BAKE)
    set(bake_flag "--bake")
  endif()
  add_custom_command(
    OUTPUT "${out}/${NAME}.h" "${out}/${NAME}.c"
    COMMAND underact-gen "${spec_abs}" -o "${out}" ${bake_flag}
    DEPENDS underact-gen "${spec_abs}"
    COMMENT "underact-gen ${NAME}"
    VERBATIM)
  configure_file("${PROJECT_SOURCE_DIR}/cmake/kernel_table.cc.in" "${out}/${NAME}_table.cc" @ONLY)
  add_library(underact_robot_${NAME} STATIC "${out}/${NAME}.c" "${out}/${NAME}_table.cc")
  target_include_directories(underact_robot_${NAME} PUBLIC "${out}")
  set_target_properties(underact_robot_${NAME} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  set_property(GLOBAL APPEND PROPERTY UNDERACT_ROBOTS ${NAME})
endfunction()
