# A project that builds underact as part of itself (add_subdirectory; FetchContent works alike):
#   cmake -S . -B build -DUNDERACT_SOURCE_DIR=/path/to/underact && cmake --build build
# underact's tests and benchmarks are off when it is not the top-level project, and
# EXCLUDE_FROM_ALL builds only what this project uses (here: underact-gen).
cmake_minimum_required(VERSION 3.25)
project(myarm_subdirectory LANGUAGES C CXX)

set(UNDERACT_SOURCE_DIR "" CACHE PATH "underact's source tree")
add_subdirectory(${UNDERACT_SOURCE_DIR} underact EXCLUDE_FROM_ALL)

underact_add_robot(myarm ${CMAKE_CURRENT_SOURCE_DIR}/../common/myarm.yaml)
add_executable(eq20 ../common/eq20.c)
target_link_libraries(eq20 PRIVATE myarm)
