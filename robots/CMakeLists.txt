# Every robot description here (YAML spec or URDF) is generated at build time and compiled into
# the runtime, named after its file. The planar arms have their derivative kernels too
# (DERIVATIVES: docs/generator.md, "Derivative kernels") and their regressor (REGRESSOR:
# docs/identification.md); the spatial ones not: iiwa7's are
# 1.5 MB of C that take minutes to compile, in each of CI's three builds (`underact linearize`
# and the LQR differentiate their M and b instead; `underact-gen --derivatives` emits them). A
# URDF wrapped by an overlay of the same stem (iiwa7.yaml names
# iiwa7.urdf and its q_c) is compiled as that overlay only.
file(GLOB _specs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.yaml ${CMAKE_CURRENT_SOURCE_DIR}/*.urdf)
list(SORT _specs)
foreach(spec IN LISTS _specs)
  get_filename_component(name ${spec} NAME_WE)  # the file is named after the robot's name
  if(spec MATCHES "\\.urdf$" AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${name}.yaml)
    continue()
  endif()
  if(name MATCHES "^(uarm2|arm3)$")
    underact_add_compiled_robot(${name} ${spec} DERIVATIVES REGRESSOR)
  else()
    underact_add_compiled_robot(${name} ${spec})
  endif()
endforeach()
