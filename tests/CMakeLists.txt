find_package(GTest REQUIRED)
include(GoogleTest)

# symskel_add_test(NAME LABEL SOURCES... [LIBS ...] [OWN_MAIN]): one GoogleTest executable, its tests discovered
# and labelled (ctest -L core|io|gui|e2e). Tests run from the build folder; SYMSKEL_SHARED_DATA points at
# ../shared/data and SYMSKEL_TEST_DATA at tests/data. OWN_MAIN: the sources define main() (the GUI tests create a
# QApplication), and the tests are listed when ctest runs rather than at build time (listing needs no display,
# running does, and the test command provides one).
set(SYMSKEL_SHARED_DATA "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH "The shared real-shape data")
function(symskel_add_test name label)
  cmake_parse_arguments(ARG "OWN_MAIN" "" "LIBS" ${ARGN})
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  if(ARG_OWN_MAIN)
    target_link_libraries(${name} PRIVATE GTest::gtest GTest::gmock ${ARG_LIBS})
    set(discovery DISCOVERY_MODE PRE_TEST)
  else()
    target_link_libraries(${name} PRIVATE GTest::gtest_main GTest::gmock ${ARG_LIBS})
    set(discovery "")
  endif()
  target_compile_definitions(${name} PRIVATE
    SYMSKEL_SHARED_DATA="${SYMSKEL_SHARED_DATA}"
    SYMSKEL_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/../data"
    SYMSKEL_CLI_PATH="$<TARGET_FILE:symskel>")
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60 ${discovery})
endfunction()

add_subdirectory(support)
add_subdirectory(core)
add_subdirectory(io)
add_subdirectory(cli)
add_subdirectory(e2e)
add_subdirectory(fuzz)
if(SYMSKEL_BUILD_STUDIO)
  add_subdirectory(gui)
endif()
