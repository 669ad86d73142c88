cmake_minimum_required(VERSION 3.25)
project(underact VERSION 0.2.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Tests, benchmarks and the layer check are for underact's own build: off by default when it is
# a subproject (add_subdirectory, FetchContent) of another.
option(UNDERACT_BUILD_TESTS "Build the Catch2 test suite" ${PROJECT_IS_TOP_LEVEL})
option(UNDERACT_BUILD_BENCH "Build the Google Benchmark programs" ${PROJECT_IS_TOP_LEVEL})
option(UNDERACT_LAYER_CHECK "Link each runtime layer alone with --no-undefined" ${PROJECT_IS_TOP_LEVEL})
# The Python package (python/, docs/python.md): built when a Python 3 with NumPy and pybind11 are
# found (python/CMakeLists.txt says which interpreter, or why not); off in a parent project.
option(UNDERACT_BUILD_PYTHON "Build the Python package underact (needs Python 3, NumPy, pybind11)"
       ${PROJECT_IS_TOP_LEVEL})
option(UNDERACT_BUILD_FUZZERS "Build the libFuzzer harnesses of fuzz/ (needs clang)" OFF)
# The robots' kernels are generated at build time by the underact-gen of this tree, or by this
# program when set (the sanitizer presets take the normal build's: generation does not depend on
# how underact-gen was compiled, and an instrumented generator is slow).
set(UNDERACT_GEN_EXECUTABLE "" CACHE FILEPATH "underact-gen that generates the robots at build time (empty: this tree's)")
# ccache, when installed, for every compilation (a rebuild, or the same sources built again by
# the examples' add_subdirectory project, is then a cache hit). OFF compiles directly.
option(UNDERACT_CCACHE "Compile through ccache when it is installed" ON)
if(UNDERACT_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER AND NOT CMAKE_C_COMPILER_LAUNCHER)
  find_program(UNDERACT_CCACHE_PROGRAM ccache)
  if(UNDERACT_CCACHE_PROGRAM)
    set(CMAKE_C_COMPILER_LAUNCHER ${UNDERACT_CCACHE_PROGRAM})
    set(CMAKE_CXX_COMPILER_LAUNCHER ${UNDERACT_CCACHE_PROGRAM})
  endif()
endif()
# Unity builds: each target's C++ sources compiled in batches of UNDERACT_UNITY_BATCH, one
# translation unit per batch, so that the headers every file includes (Eigen, fmt, Catch2, the
# standard library) are parsed and their templates instantiated once per batch, not per file.
# Measured on the 2-core machine, 7 of runtime/sim's test files: 38.0 s one by one, 12.8 s as one
# unit. The generated robots' C files are compiled alone (cmake/UnderactRobot.cmake). OFF compiles
# each file alone (a developer's edit-compile loop of one file).
option(UNDERACT_UNITY_BUILD "Compile each target's C++ sources in batches (unity build)" ON)
set(UNDERACT_UNITY_BATCH 8 CACHE STRING "Source files per unity batch")
if(UNDERACT_UNITY_BUILD AND NOT DEFINED CMAKE_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE ${UNDERACT_UNITY_BATCH})
endif()
# `mpirun -n N underact sweep …` (runtime/sweep/): on when MPI is found, OFF builds threads only.
option(UNDERACT_WITH_MPI "Build underact sweep with MPI when it is found" ON)
# Sanitizers (CMakePresets.json: asan, tsan): "address" = ASan + UBSan, "thread" = TSan. Every
# target is instrumented; a UBSan finding aborts (no recovery), so the test that met it fails.
set(UNDERACT_SANITIZE "" CACHE STRING "Sanitizers: empty, address (ASan + UBSan) or thread (TSan)")
set_property(CACHE UNDERACT_SANITIZE PROPERTY STRINGS "" address thread)
if(UNDERACT_SANITIZE STREQUAL "address")
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  # Eigen stops trusting malloc's alignment under ASan (__SANITIZE_ADDRESS__) and frees with its
  # own aligned free, while a prebuilt library (KDL) allocated the same Eigen vectors with plain
  # malloc: freeing one of KDL's in our code is then a heap-buffer-overflow. ASan's malloc is
  # 16-byte aligned, as Eigen needs: say so, and both sides allocate alike.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
  add_link_options(-fsanitize=address,undefined)
elseif(UNDERACT_SANITIZE STREQUAL "thread")
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
elseif(NOT UNDERACT_SANITIZE STREQUAL "")
  message(FATAL_ERROR "UNDERACT_SANITIZE: expected address or thread, got '${UNDERACT_SANITIZE}'")
endif()
# libFuzzer's coverage (fuzz/CMakeLists.txt) in the code the harnesses fuzz: the loaders (the
# description layer, the scenario and experiment files' parsers). Only there, so that a build of
# the whole suite beside the harnesses (the asan preset, as CI builds them) runs its simulations
# without the coverage counters.
set(UNDERACT_FUZZ_COVERAGE "")
if(UNDERACT_BUILD_FUZZERS AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  set(UNDERACT_FUZZ_COVERAGE -fsanitize=fuzzer-no-link)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
# URDF import (description/urdf_reader.h): Debian's liburdfdom-dev, built on TinyXML.
find_package(urdfdom REQUIRED CONFIG)

add_compile_options(-Wall -Wextra)
# GCC 12 warns of overlapping memcpy inside std::string's own headers at -O3: a false positive
# (GCC bug 105329), silenced so that real warnings stand out.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-Wno-restrict>)
endif()
# Clang reports each batched kernel loop it does not vectorise (-Wpass-failed): a remark, not a
# defect (GCC builds them with target_clones; clang, in the sanitizer builds, without).
if(CMAKE_C_COMPILER_ID MATCHES "Clang")
  add_compile_options($<$<COMPILE_LANGUAGE:C>:-Wno-pass-failed>)
endif()

# Sources include each other from the top: "description/robot_spec.h", "runtime/model/params.h".
include_directories(${PROJECT_SOURCE_DIR})

# The version generated code and the kernel cache record (description/structure_hash.h) is this one.
file(STRINGS "${PROJECT_SOURCE_DIR}/description/structure_hash.h" _version_line REGEX "kUnderactVersion = ")
if(NOT _version_line MATCHES "\"${PROJECT_VERSION}\"")
  message(FATAL_ERROR "description/structure_hash.h's kUnderactVersion is not ${PROJECT_VERSION}")
endif()

include(cmake/UnderactRobot.cmake)
include(cmake/UnderactCompiledRobot.cmake)
include(cmake/UnderactLayer.cmake)

add_subdirectory(description)
add_subdirectory(generator)
add_subdirectory(robots)
add_subdirectory(runtime)

# The reference peers (KDL, MuJoCo) serve the tests and the benchmarks.
if(UNDERACT_BUILD_TESTS OR UNDERACT_BUILD_BENCH)
  add_subdirectory(bench/peers)
endif()
if(UNDERACT_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# enable_testing() here, in the top folder, so that ctest finds the tests of every folder (the
# fuzz preset builds no Catch2 tests but registers one fuzz test per harness).
if(UNDERACT_BUILD_TESTS OR UNDERACT_BUILD_FUZZERS)
  enable_testing()
endif()
if(UNDERACT_BUILD_TESTS)
  add_subdirectory(tests)
endif()
# After enable_testing(): it registers its pytest suite.
if(UNDERACT_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(UNDERACT_BUILD_TESTS OR UNDERACT_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

include(cmake/UnderactInstall.cmake)
# `ninja api_docs`: the API reference (docs/api.md), when Doxygen is found.
include(cmake/UnderactDocs.cmake)

# Refresh the checked-in generated/ (the paper's two arms of robots/, with their derivative kernels
# and the regressor, as robots/CMakeLists.txt compiles them; the drift test compares them with the
# build).
set(_update_commands "")
foreach(robot uarm2 arm3)
  list(APPEND _update_commands COMMAND underact-gen ${PROJECT_SOURCE_DIR}/robots/${robot}.yaml
       --derivatives --regressor -o ${PROJECT_SOURCE_DIR}/generated/${robot})
endforeach()
add_custom_target(update_generated ${_update_commands} COMMENT "Refreshing generated/" VERBATIM)
