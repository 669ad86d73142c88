# The spec loader: linked by the generator and the runtime alike.
add_library(underact_spec STATIC yaml_node.cc robot_spec.cc structure_hash.cc)
target_link_libraries(underact_spec PUBLIC yaml-cpp fmt::fmt)
set_target_properties(underact_spec PROPERTIES POSITION_INDEPENDENT_CODE ON)
add_library(underact::spec ALIAS underact_spec)
target_include_directories(underact_spec PUBLIC "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>"
                                                "$<INSTALL_INTERFACE:include/underact>")
set_target_properties(underact_spec PROPERTIES EXPORT_NAME spec)
# GCC 12 warns inside yaml-cpp 0.7's own inline headers (false positives at -O2).
target_compile_options(underact_spec PRIVATE -Wno-dangling-pointer -Wno-maybe-uninitialized -Wno-restrict)
