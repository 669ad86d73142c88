# Every robot description here (YAML spec or URDF) is generated at build time and compiled into
# the runtime, named after its file, with its derivative kernels (DERIVATIVES: docs/generator.md,
# "Derivative kernels"). A URDF wrapped by an overlay of the same stem (iiwa7.yaml names
# iiwa7.urdf and its q_c) is compiled as that overlay only.
file(GLOB _specs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.yaml ${CMAKE_CURRENT_SOURCE_DIR}/*.urdf)
list(SORT _specs)
foreach(spec IN LISTS _specs)
  get_filename_component(name ${spec} NAME_WE)  # the file is named after the robot's name
  if(spec MATCHES "\\.urdf$" AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${name}.yaml)
    continue()
  endif()
  underact_add_compiled_robot(${name} ${spec} DERIVATIVES)
endforeach()
