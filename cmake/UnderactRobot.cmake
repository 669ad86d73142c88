# underact_add_robot(NAME SPEC [BAKE] [FORWARD_DYNAMICS auto|ldlt|aba])
#
# Runs underact-gen on SPEC at build time into ${PROJECT_BINARY_DIR}/generated/NAME/ and makes
# the static library `underact_robot_NAME`: the generated C kernels (NAME.h, NAME.c) plus the
# runtime's kernel table for them (NAME_table.cc, from cmake/kernel_table.cc.in). NAME must be
# the spec's `name` (the C prefix of the generated code). Every robot added is recorded in the
# global property UNDERACT_ROBOTS. FORWARD_DYNAMICS forces the method of NAME_forward_dynamics
# (default: auto, the one with the shorter critical path).
function(underact_add_robot NAME SPEC)
  cmake_parse_arguments(R "BAKE" "FORWARD_DYNAMICS" "" ${ARGN})
  get_filename_component(spec_abs "${SPEC}" ABSOLUTE)
  set(out "${PROJECT_BINARY_DIR}/generated/${NAME}")
  set(gen_flags "")
  if(R_BAKE)
    set(gen_flags "--bake")
  endif()
  if(R_FORWARD_DYNAMICS)
    list(APPEND gen_flags "--forward-dynamics=${R_FORWARD_DYNAMICS}")
  endif()
  add_custom_command(
    OUTPUT "${out}/${NAME}.h" "${out}/${NAME}.c"
    COMMAND underact-gen "${spec_abs}" -o "${out}" ${gen_flags}
    DEPENDS underact-gen "${spec_abs}"
    COMMENT "underact-gen ${NAME}"
    VERBATIM)
  configure_file("${PROJECT_SOURCE_DIR}/cmake/kernel_table.cc.in" "${out}/${NAME}_table.cc" @ONLY)
  add_library(underact_robot_${NAME} STATIC "${out}/${NAME}.c" "${out}/${NAME}_table.cc")
  target_include_directories(underact_robot_${NAME} PUBLIC "${out}")
  # The batched kernels' sin and cos from glibc's libmvec, and an AVX2 build of each beside the
  # baseline (NAME.c's head), where GCC targets x86-64 and libmvec is there.
  find_library(UNDERACT_LIBMVEC_LIBRARY mvec)
  if(UNDERACT_LIBMVEC_LIBRARY AND CMAKE_C_COMPILER_ID STREQUAL "GNU"
     AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
    target_compile_definitions(underact_robot_${NAME} PRIVATE UNDERACT_LIBMVEC)
    target_link_libraries(underact_robot_${NAME} PUBLIC ${UNDERACT_LIBMVEC_LIBRARY})
  endif()
  set_property(GLOBAL APPEND PROPERTY UNDERACT_ROBOTS ${NAME})
endfunction()
