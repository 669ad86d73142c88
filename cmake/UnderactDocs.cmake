# The API reference (docs/api.md): Doxygen over the C ABI (runtime/model/kernel_table.h and
# generated/uarm2/uarm2.h, the checked-in example of the header underact-gen writes) and the
# public headers of description/ and runtime/. `ninja api_docs` writes HTML into
# BUILD/api_docs/html (never into the source tree). Any warning fails the target: a doc comment
# that does not parse, a parameter documented that the signature lacks, a broken reference.
# Members without a comment are listed all the same (EXTRACT_ALL), with no warning for them.
# Defined only when Doxygen is found (Debian: doxygen, in debian-packages.txt) and underact is
# the top-level project; not part of ALL.
if(NOT PROJECT_IS_TOP_LEVEL)
  return()
endif()
find_package(Doxygen QUIET)
if(NOT DOXYGEN_FOUND)
  message(STATUS "underact API reference: no Doxygen, no api_docs target")
  return()
endif()

# In a function, so that the DOXYGEN_ settings stay out of the including scope.
function(_underact_api_docs)
  set(DOXYGEN_PROJECT_NAME "underact")
  set(DOXYGEN_PROJECT_NUMBER "${PROJECT_VERSION}")
  set(DOXYGEN_PROJECT_BRIEF "Modeller and controller compiler for underactuated manipulators")
  set(DOXYGEN_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/api_docs")
  set(DOXYGEN_STRIP_FROM_PATH "${PROJECT_SOURCE_DIR}")
  set(DOXYGEN_STRIP_FROM_INC_PATH "${PROJECT_SOURCE_DIR}")
  set(DOXYGEN_FULL_PATH_NAMES YES)
  set(DOXYGEN_USE_MDFILE_AS_MAINPAGE "${PROJECT_SOURCE_DIR}/docs/api.md")
  set(DOXYGEN_FILE_PATTERNS "*.h")
  set(DOXYGEN_RECURSIVE YES)
  set(DOXYGEN_EXTRACT_ALL YES)
  set(DOXYGEN_EXTRACT_STATIC YES)
  set(DOXYGEN_OPTIMIZE_OUTPUT_FOR_C NO)
  # The generated header's portability macros, expanded away in the signatures shown.
  set(DOXYGEN_MACRO_EXPANSION YES)
  set(DOXYGEN_EXPAND_ONLY_PREDEF YES)
  set(DOXYGEN_PREDEFINED "UNDERACT_NOEXCEPT=" "UNDERACT_RESTRICT=")
  set(DOXYGEN_QUIET YES)
  set(DOXYGEN_WARNINGS YES)
  set(DOXYGEN_WARN_IF_DOC_ERROR YES)
  set(DOXYGEN_WARN_NO_PARAMDOC YES)
  set(DOXYGEN_WARN_AS_ERROR FAIL_ON_WARNINGS)
  set(DOXYGEN_GENERATE_HTML YES)
  set(DOXYGEN_GENERATE_LATEX NO)
  set(DOXYGEN_HAVE_DOT NO)
  set(DOXYGEN_HTML_TIMESTAMP NO)
  set(DOXYGEN_SEARCHENGINE NO)

  doxygen_add_docs(api_docs
    "${PROJECT_SOURCE_DIR}/docs/api.md"
    "${PROJECT_SOURCE_DIR}/generated/uarm2/uarm2.h"
    "${PROJECT_SOURCE_DIR}/description"
    "${PROJECT_SOURCE_DIR}/runtime"
    WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
    COMMENT "API reference (Doxygen) into ${PROJECT_BINARY_DIR}/api_docs/html")
endfunction()
_underact_api_docs()
