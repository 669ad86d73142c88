# underact_add_compiled_robot(NAME SPEC [BAKE] [DERIVATIVES] [REGRESSOR] [FORWARD_DYNAMICS m])
# (underact's own build only)
#
# A robot compiled into the runtime: underact_add_robot() into ${PROJECT_BINARY_DIR}/generated/
# NAME as the library `underact_robot_NAME` (its kernels and its kernel table, NAME_table.c).
# Every robot added is recorded in the global property
# UNDERACT_ROBOTS, which the model layer reads (runtime/model/CMakeLists.txt).
function(underact_add_compiled_robot NAME SPEC)
  cmake_parse_arguments(R "BAKE;DERIVATIVES;REGRESSOR" "FORWARD_DYNAMICS" "" ${ARGN})
  set(bake "")
  if(R_BAKE)
    set(bake BAKE)
  endif()
  if(R_DERIVATIVES)
    list(APPEND bake DERIVATIVES)
  endif()
  if(R_REGRESSOR)
    list(APPEND bake REGRESSOR)
  endif()
  if(R_FORWARD_DYNAMICS)
    list(APPEND bake FORWARD_DYNAMICS ${R_FORWARD_DYNAMICS})
  endif()
  set(out "${PROJECT_BINARY_DIR}/generated/${NAME}")
  underact_add_robot(${NAME} ${SPEC} ${bake} OUTPUT_DIR "${out}" TARGET underact_robot_${NAME})
  # No include folder for those who link it (the model layer does, privately): adding a robot
  # then compiles only that robot and the registry. A program that includes NAME.h adds
  # ${PROJECT_BINARY_DIR}/generated/NAME itself.
  set_property(TARGET underact_robot_${NAME} PROPERTY INTERFACE_INCLUDE_DIRECTORIES "")
  target_include_directories(underact_robot_${NAME} PRIVATE "${out}")
  set_property(GLOBAL APPEND PROPERTY UNDERACT_ROBOTS ${NAME})
endfunction()
