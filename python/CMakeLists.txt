# The Python package `underact` (docs/python.md): the pybind11 extension underact._underact
# beside python/underact/*.py, laid out in the build tree as ${CMAKE_BINARY_DIR}/python/underact/
# (PYTHONPATH=build/python imports it) and installed into UNDERACT_PYTHON_INSTALL_DIR.
#
# The interpreter: Python3_EXECUTABLE if given; else the first of `python3` on PATH and
# /usr/bin/python3 that imports NumPy (a pyenv or virtualenv python3 first on PATH often has
# none, Debian's python3-numpy serves /usr/bin/python3). Without one, or without pybind11, the
# package is not built and the configure step says why.

# Not in sanitizer or fuzzing builds: an instrumented extension cannot be loaded into an
# uninstrumented Python (the sanitizer's runtime must come first in the process).
if(UNDERACT_SANITIZE OR UNDERACT_BUILD_FUZZERS)
  message(STATUS "underact Python package not built: sanitizer or fuzzing build")
  return()
endif()

if(NOT DEFINED Python3_EXECUTABLE)
  find_program(_underact_path_python3 python3 NO_CACHE)
  foreach(candidate IN ITEMS "${_underact_path_python3}" /usr/bin/python3)
    if(candidate AND EXISTS "${candidate}")
      execute_process(COMMAND "${candidate}" -c "import numpy" RESULT_VARIABLE _numpy_missing
                      OUTPUT_QUIET ERROR_QUIET)
      if(NOT _numpy_missing)
        set(Python3_EXECUTABLE "${candidate}" CACHE FILEPATH "The Python of the underact package")
        break()
      endif()
    endif()
  endforeach()
  if(NOT DEFINED Python3_EXECUTABLE)
    message(STATUS "underact Python package not built: no python3 with NumPy (install python3-numpy, or set Python3_EXECUTABLE)")
    return()
  endif()
endif()

find_package(Python3 3.8 COMPONENTS Interpreter Development.Module)
if(NOT Python3_FOUND)
  message(STATUS "underact Python package not built: no Python 3 headers for ${Python3_EXECUTABLE} (install python3-dev)")
  return()
endif()
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "underact Python package not built: pybind11 not found (install pybind11-dev)")
  return()
endif()
message(STATUS "underact Python package: ${Python3_EXECUTABLE} (Python ${Python3_VERSION}), pybind11 ${pybind11_VERSION}")

include(GNUInstallDirs)
set(_package_dir ${CMAKE_BINARY_DIR}/python/underact)
pybind11_add_module(underact_python MODULE NO_EXTRAS underact_module.cc robot.cc simulate.cc sweep.cc
  batch.cc identify.cc excite.cc)
set_target_properties(underact_python PROPERTIES
  OUTPUT_NAME _underact
  LIBRARY_OUTPUT_DIRECTORY ${_package_dir}
  # Found beside the static layers it links; nothing else of underact's is loaded.
  CXX_VISIBILITY_PRESET hidden)
target_link_libraries(underact_python PRIVATE underact_sweep underact_sim underact_ident yaml-cpp fmt::fmt)

# The pure-Python part, copied next to the extension (again whenever it changes).
file(GLOB _package_py CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/underact/*.py)
foreach(file IN LISTS _package_py)
  get_filename_component(name ${file} NAME)
  configure_file(${file} ${_package_dir}/${name} COPYONLY)
endforeach()

# Install: PREFIX/UNDERACT_PYTHON_INSTALL_DIR/underact/. The default is the interpreter's own
# site-packages relative to its prefix: lib/python3/dist-packages for Debian's python3 (its
# deb_system scheme), lib/pythonX.Y/site-packages elsewhere.
execute_process(
  COMMAND "${Python3_EXECUTABLE}" -c
    "import sysconfig; s = 'deb_system' if 'deb_system' in sysconfig.get_scheme_names() else 'posix_prefix'; print(sysconfig.get_path('platlib', s, vars={'platbase': '', 'base': ''}).lstrip('/'))"
  OUTPUT_VARIABLE _site OUTPUT_STRIP_TRAILING_WHITESPACE)
set(UNDERACT_PYTHON_INSTALL_DIR "${_site}" CACHE STRING
    "Where cmake --install puts the underact Python package, relative to the prefix")
install(TARGETS underact_python LIBRARY DESTINATION ${UNDERACT_PYTHON_INSTALL_DIR}/underact)
install(FILES ${_package_py} DESTINATION ${UNDERACT_PYTHON_INSTALL_DIR}/underact)
# The installed package finds the installed underact-gen (for arms not compiled in) from its
# own location.
file(RELATIVE_PATH _to_bin /${UNDERACT_PYTHON_INSTALL_DIR}/underact /${CMAKE_INSTALL_BINDIR}/underact-gen)
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/_install_paths.py
     CONTENT "# Written by CMake for the installed package.\nUNDERACT_GEN = \"${_to_bin}\"\n")
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/_install_paths.py DESTINATION ${UNDERACT_PYTHON_INSTALL_DIR}/underact)

# The tests (tests/python/, pytest): run by ctest with the build tree's package and programs.
if(UNDERACT_BUILD_TESTS)
  execute_process(COMMAND "${Python3_EXECUTABLE}" -c "import pytest" RESULT_VARIABLE _pytest_missing
                  OUTPUT_QUIET ERROR_QUIET)
  if(_pytest_missing)
    message(STATUS "underact Python tests not registered: ${Python3_EXECUTABLE} has no pytest (install python3-pytest)")
  else()
    add_test(NAME python
      COMMAND "${Python3_EXECUTABLE}" -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/python)
    # COST: started early on a fresh build (tests/CMakeLists.txt, the examples test).
    set_tests_properties(python PROPERTIES LABELS python COST 2000
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;UNDERACT_SOURCE_DIR=${PROJECT_SOURCE_DIR};UNDERACT_PROGRAM=$<TARGET_FILE:underact>")
  endif()
endif()
