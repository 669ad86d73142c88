# Reference peers: independent engines that tests cross-check against and that the
# benchmarks time beside our own code. Built for the tests and for bench/.

# MuJoCo. Debian's mujocoConfig.cmake names an include folder (libqhull_r) that the package
# does not install, so find it by hand.
find_library(MUJOCO_LIBRARY mujoco REQUIRED)
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
add_library(underact_mujoco INTERFACE)
target_link_libraries(underact_mujoco INTERFACE ${MUJOCO_LIBRARY})
target_include_directories(underact_mujoco SYSTEM INTERFACE ${MUJOCO_INCLUDE_DIR})

# Orocos KDL: its config gives variables only, no imported target.
find_package(orocos_kdl REQUIRED)
add_library(underact_kdl INTERFACE)
target_link_libraries(underact_kdl INTERFACE ${orocos_kdl_LIBRARIES})
target_include_directories(underact_kdl SYSTEM INTERFACE ${orocos_kdl_INCLUDE_DIRS})

add_library(underact_peers STATIC mujoco_chain.cc mujoco_step.cc mujoco_run.cc kdl_chain.cc)
target_link_libraries(underact_peers PUBLIC underact_runtime underact_mujoco underact_kdl fmt::fmt)
