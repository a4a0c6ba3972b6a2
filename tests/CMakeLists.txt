find_package(GTest REQUIRED)
include(GoogleTest)

# symskel_add_test(NAME LABEL SOURCES... [LIBS ...]): one GoogleTest executable, its tests discovered and
# labelled (ctest -L core|io|gui|e2e). Tests run from the build folder; SYMSKEL_SHARED_DATA points at
# ../shared/data and SYMSKEL_TEST_DATA at tests/data.
set(SYMSKEL_SHARED_DATA "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH "The shared real-shape data")
function(symskel_add_test name label)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE GTest::gtest_main GTest::gmock ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE
    SYMSKEL_SHARED_DATA="${SYMSKEL_SHARED_DATA}"
    SYMSKEL_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/../data"
    SYMSKEL_CLI_PATH="$<TARGET_FILE:symskel>")
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(support)
add_subdirectory(core)
add_subdirectory(io)
add_subdirectory(cli)
add_subdirectory(e2e)
