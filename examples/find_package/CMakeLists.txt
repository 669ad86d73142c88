# A project of its own that uses an installed underact:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/where/underact/is/installed && cmake --build build
cmake_minimum_required(VERSION 3.25)
project(myarm_find_package LANGUAGES C CXX)

find_package(underact 0.2 REQUIRED)

# Generates myarm.h / myarm.c at build time (again when the spec changes): the target `myarm`.
underact_add_robot(myarm ${CMAKE_CURRENT_SOURCE_DIR}/../common/myarm.yaml)

add_executable(eq20 ../common/eq20.c)
target_link_libraries(eq20 PRIVATE myarm)

# A spatial arm from a URDF, the same way: the target `arm3d`.
underact_add_robot(arm3d ${CMAKE_CURRENT_SOURCE_DIR}/../common/arm3d.urdf)
add_executable(tip3d ../common/tip3d.c)
target_link_libraries(tip3d PRIVATE arm3d)

# underact's own libraries, for the numeric model to compare with.
add_executable(compare ../common/compare.cc)
set_target_properties(compare PROPERTIES CXX_STANDARD 20)
target_link_libraries(compare PRIVATE myarm underact::model)
