# underact_add_robot(NAME SPEC [BAKE] [OUTPUT_DIR dir] [TARGET target])
#
# Runs underact-gen on SPEC at build time (again whenever SPEC or underact-gen changes) into
# OUTPUT_DIR (default: ${CMAKE_CURRENT_BINARY_DIR}/underact/NAME) and makes the static C library
# TARGET (default: NAME) of the generated kernels NAME.h and NAME.c, with that folder as its
# include directory and no dependency beyond libm. NAME must be the spec's `name` (the C prefix
# of the generated code). BAKE folds the spec's parameter values in as constants.
#
# It works the same from an install (find_package(underact)) and from add_subdirectory() or
# FetchContent: the generator is the target `underact-gen` in the tree, `underact::gen` when
# installed.
function(underact_add_robot NAME SPEC)
  cmake_parse_arguments(R "BAKE" "OUTPUT_DIR;TARGET" "" ${ARGN})
  if(R_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "underact_add_robot: unknown arguments ${R_UNPARSED_ARGUMENTS}")
  endif()
  get_filename_component(spec_abs "${SPEC}" ABSOLUTE)
  set(out "${R_OUTPUT_DIR}")
  if(NOT out)
    set(out "${CMAKE_CURRENT_BINARY_DIR}/underact/${NAME}")
  endif()
  set(target "${R_TARGET}")
  if(NOT target)
    set(target "${NAME}")
  endif()
  if(TARGET underact-gen)
    set(gen underact-gen)
  elseif(TARGET underact::gen)
    set(gen underact::gen)
  else()
    message(FATAL_ERROR "underact_add_robot: no underact-gen (find_package(underact) first)")
  endif()
  set(bake_flag "")
  if(R_BAKE)
    set(bake_flag "--bake")
  endif()
  add_custom_command(
    OUTPUT "${out}/${NAME}.h" "${out}/${NAME}.c"
    COMMAND ${gen} "${spec_abs}" -o "${out}" ${bake_flag}
    DEPENDS ${gen} "${spec_abs}"
    COMMENT "underact-gen ${NAME}"
    VERBATIM)
  add_library(${target} STATIC "${out}/${NAME}.c" "${out}/${NAME}.h")
  set_target_properties(${target} PROPERTIES LINKER_LANGUAGE C POSITION_INDEPENDENT_CODE ON)
  target_include_directories(${target} PUBLIC "$<BUILD_INTERFACE:${out}>")
  find_library(UNDERACT_LIBM m)
  if(UNDERACT_LIBM)
    target_link_libraries(${target} PUBLIC ${UNDERACT_LIBM})
  endif()
endfunction()
