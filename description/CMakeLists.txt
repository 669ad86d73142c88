# The robot-description layer (the YAML spec loader; the URDF reader and its parts, urdf_*.h):
# linked by the generator and the runtime alike.
# urdfdom (found in the top CMakeLists.txt) reads a URDF's values; TinyXML, the XML parser
# urdfdom itself links (its imported target names libtinyxml), gives the reader each element's
# line and the <transmission> and <ros2_control> blocks urdfdom does not keep.
add_library(underact_description STATIC yaml_node.cc robot_spec.cc structure_hash.cc mjcf.cc
  rigid_body.cc plane.cc planar_form.cc urdf_document.cc urdf_frames.cc urdf_chain.cc urdf_actuation.cc urdf_inertia.cc
  urdf_overlay.cc urdf_reader.cc robot_description.cc)
target_link_libraries(underact_description PUBLIC yaml-cpp fmt::fmt
  PRIVATE urdfdom::urdfdom_model Eigen3::Eigen)
set_target_properties(underact_description PROPERTIES POSITION_INDEPENDENT_CODE ON)
add_library(underact::description ALIAS underact_description)
target_compile_options(underact_description PRIVATE ${UNDERACT_FUZZ_COVERAGE})  # the loaders
target_include_directories(underact_description PUBLIC "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>"
                                                "$<INSTALL_INTERFACE:include/underact>")
set_target_properties(underact_description PROPERTIES EXPORT_NAME description)
# GCC 12 warns inside yaml-cpp 0.7's own inline headers (false positives at -O2).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(underact_description PRIVATE -Wno-dangling-pointer -Wno-maybe-uninitialized -Wno-restrict)
endif()
