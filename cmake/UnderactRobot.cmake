# underact_add_robot(NAME SPEC [BAKE] [DERIVATIVES] [REGRESSOR]
#                    [FORWARD_DYNAMICS auto|ldlt|aba] [OUTPUT_DIR dir] [TARGET target]
#                    [DEPENDS file...])
#
# Runs underact-gen on SPEC at build time (again whenever SPEC or underact-gen changes) into
# OUTPUT_DIR (default: ${CMAKE_CURRENT_BINARY_DIR}/underact/NAME) and makes the static C library
# TARGET (default: NAME) of the generated kernels NAME.h and NAME.c and their kernel table
# NAME_table.c (for make_generated_model in C++), with that folder as its
# include directory and no dependency beyond libm (and glibc's libmvec, where it is there, for
# the batched kernels' sin and cos). NAME must be the spec's `name` (the C prefix of the
# generated code). SPEC is a YAML spec, a URDF or a URDF overlay (docs/spec.md); DEPENDS names
# further files it reads (an overlay's URDF), so that a change to them regenerates too. BAKE
# folds the spec's parameter values in as constants; DERIVATIVES also emits the derivative
# kernels (underact-gen --derivatives; without, their table pointers are NULL: they make a
# 7-joint arm compile for four times as long, docs/generator.md "Derivative kernels");
# REGRESSOR also emits the regressor kernel (underact-gen --regressor, docs/identification.md);
# FORWARD_DYNAMICS forces
# the method of NAME_forward_dynamics (default: auto, the one with the shorter critical path).
#
# It works the same from an install (find_package(underact)) and from add_subdirectory() or
# FetchContent: the generator is the target `underact-gen` in the tree, `underact::gen` when
# installed.
function(underact_add_robot NAME SPEC)
  cmake_parse_arguments(R "BAKE;DERIVATIVES;REGRESSOR" "FORWARD_DYNAMICS;OUTPUT_DIR;TARGET"
                        "DEPENDS" ${ARGN})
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
  if(UNDERACT_GEN_EXECUTABLE)
    set(gen "${UNDERACT_GEN_EXECUTABLE}")
  elseif(TARGET underact-gen)
    set(gen underact-gen)
  elseif(TARGET underact::gen)
    set(gen underact::gen)
  else()
    message(FATAL_ERROR "underact_add_robot: no underact-gen (find_package(underact) first)")
  endif()
  set(gen_flags "")
  if(R_BAKE)
    list(APPEND gen_flags "--bake")
  endif()
  if(R_DERIVATIVES)
    list(APPEND gen_flags "--derivatives")
  endif()
  if(R_REGRESSOR)
    list(APPEND gen_flags "--regressor")
  endif()
  if(R_FORWARD_DYNAMICS)
    list(APPEND gen_flags "--forward-dynamics=${R_FORWARD_DYNAMICS}")
  endif()
  add_custom_command(
    OUTPUT "${out}/${NAME}.h" "${out}/${NAME}.c" "${out}/${NAME}_table.c"
    COMMAND ${gen} "${spec_abs}" -o "${out}" ${gen_flags}
    DEPENDS ${gen} "${spec_abs}" ${R_DEPENDS}
    COMMENT "underact-gen ${NAME}"
    VERBATIM)
  # NAME_table.c: the kernel table that make_generated_model (runtime/model/generated_model.h)
  # takes, kernel_table_NAME(); plain C like NAME.c, so a program of C alone links it unused.
  add_library(${target} STATIC "${out}/${NAME}.c" "${out}/${NAME}.h" "${out}/${NAME}_table.c")
  # UNITY_BUILD OFF: the kernels and the table are compiled alone, whatever the project's
  # CMAKE_UNITY_BUILD (each is one large function body; batching them saves nothing).
  set_target_properties(${target} PROPERTIES LINKER_LANGUAGE C POSITION_INDEPENDENT_CODE ON
                                             UNITY_BUILD OFF)
  target_include_directories(${target} PUBLIC "$<BUILD_INTERFACE:${out}>")
  find_library(UNDERACT_LIBM m)
  if(UNDERACT_LIBM)
    target_link_libraries(${target} PUBLIC ${UNDERACT_LIBM})
  endif()
  # The batched kernels' sin and cos from glibc's libmvec, and an AVX2 build of each beside the
  # baseline (NAME.c's head), where GCC targets x86-64 and libmvec is there. Not under TSan:
  # target_clones dispatch through ifunc resolvers that the dynamic loader runs before TSan's
  # runtime is up, and TSan instruments them (a crash at load, before main).
  find_library(UNDERACT_LIBMVEC_LIBRARY mvec)
  if(UNDERACT_LIBMVEC_LIBRARY AND CMAKE_C_COMPILER_ID STREQUAL "GNU"
     AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND NOT UNDERACT_SANITIZE STREQUAL "thread")
    target_compile_definitions(${target} PRIVATE UNDERACT_LIBMVEC)
    target_link_libraries(${target} PUBLIC ${UNDERACT_LIBMVEC_LIBRARY})
  endif()
endfunction()
