# symskel::version — what a SymSkel executable says about itself: the release (the project VERSION), the git
# revision it was built from and the paper it implements (`symskel --version`, the studio's About box). No
# dependencies. A library of its own, so that a new commit recompiles one file and relinks the two executables,
# not the libraries and the tests.
#
# The revision is written into a generated header at every build, by a script that rewrites the header only when
# the revision changed: a build without a new commit recompiles nothing, one after it only src/version.cpp.
find_package(Git QUIET)
set(SYMSKEL_REVISION_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/symskel_revision.h)
add_custom_target(symskel_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DGIT=${GIT_EXECUTABLE}
          -DVERSION=${PROJECT_VERSION} -DOUTPUT=${SYMSKEL_REVISION_HEADER}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/write_revision_header.cmake
  BYPRODUCTS ${SYMSKEL_REVISION_HEADER}
  VERBATIM)

add_library(symskel_version STATIC src/version.cpp ${SYMSKEL_REVISION_HEADER})
add_library(symskel::version ALIAS symskel_version)
add_dependencies(symskel_version symskel_revision)
target_include_directories(symskel_version PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                           PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_options(symskel_version PRIVATE -Wall -Wextra -Wpedantic)
