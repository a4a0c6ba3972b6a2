# Fuzzing the readers (issue 8). fuzz_readers.cpp lists every reader as the fuzz targets run it; it is built
#  - in the normal build (SYMSKEL_BUILD_TESTS) into fuzz_regression_tests (label io): the seed corpus and every
#    input the fuzzers found, read by the same code, with no fuzzer involved;
#  - with -DSYMSKEL_FUZZ=ON (clang only; scripts/fuzz.sh) into one libFuzzer executable per reader,
#    fuzz_<target>, with ASan and UBSan.
set(SYMSKEL_FUZZ_TARGETS ply xyz pcd off obj stl cg polylines swc tgf parent_list joints_csv joints_json params result
    surface_map truth)

if(SYMSKEL_BUILD_TESTS)
  set(regression_libs symskel::io symskel::core)
  set(regression_sources fuzz_regression_test.cpp fuzz_readers.cpp)
  if(SYMSKEL_BUILD_STUDIO)
    # The session reader is the studio's, but needs Qt Core only: compiled in here, the test needs no display,
    # VTK or studio library.
    find_package(Qt6 6.4 REQUIRED COMPONENTS Core)
    list(APPEND regression_sources session_reader.cpp ${CMAKE_SOURCE_DIR}/gui/session_file.cpp)
    list(APPEND regression_libs Qt6::Core)
  endif()
  symskel_add_test(fuzz_regression_tests io ${regression_sources} LIBS ${regression_libs})
  target_include_directories(fuzz_regression_tests PRIVATE ${CMAKE_SOURCE_DIR}/gui)
  target_compile_definitions(fuzz_regression_tests PRIVATE SYMSKEL_FUZZ_INPUTS="${CMAKE_CURRENT_SOURCE_DIR}"
                             $<$<BOOL:${SYMSKEL_BUILD_STUDIO}>:SYMSKEL_FUZZ_SESSION>)
endif()

if(NOT SYMSKEL_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SYMSKEL_FUZZ needs clang (libFuzzer), found ${CMAKE_CXX_COMPILER_ID}: configure with "
                      "-DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang, or run scripts/fuzz.sh")
endif()
find_package(ZLIB REQUIRED)
find_package(Qt6 6.4 REQUIRED COMPONENTS Core)

# The readers and the part of core they call (the parameter table, skeleton validation, the result writer's region
# confidence), compiled once with coverage instrumentation and the sanitizers. The fuzzers need nothing else of core and io, and leaving the rest
# out keeps the clang build short in CI; a reader that starts to call more of core fails to link here.
set(fuzz_flags -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer
    -O1 -g)
set(fuzz_link_flags -fsanitize=fuzzer,address,undefined)
add_library(symskel_fuzz_readers STATIC
  ${CMAKE_SOURCE_DIR}/core/src/params.cpp
  ${CMAKE_SOURCE_DIR}/core/src/skeleton_graph.cpp
  ${CMAKE_SOURCE_DIR}/core/src/geometry.cpp
  ${CMAKE_SOURCE_DIR}/core/src/memory.cpp
  ${CMAKE_SOURCE_DIR}/core/src/confidence.cpp
  ${CMAKE_SOURCE_DIR}/core/src/point_index.cpp
  ${CMAKE_SOURCE_DIR}/io/src/parsing.cpp
  ${CMAKE_SOURCE_DIR}/io/src/memory_limit.cpp
  ${CMAKE_SOURCE_DIR}/io/src/cloud_io.cpp
  ${CMAKE_SOURCE_DIR}/io/src/skeleton_io.cpp
  ${CMAKE_SOURCE_DIR}/io/src/joint_skeleton.cpp
  ${CMAKE_SOURCE_DIR}/io/src/joint_skeleton_csv.cpp
  ${CMAKE_SOURCE_DIR}/io/src/json_support.cpp
  ${CMAKE_SOURCE_DIR}/io/src/result_io.cpp
  ${CMAKE_SOURCE_DIR}/io/src/completed_cloud.cpp
  ${CMAKE_SOURCE_DIR}/io/src/symmetry_truth.cpp
  ${CMAKE_SOURCE_DIR}/io/src/output.cpp
  ${CMAKE_SOURCE_DIR}/gui/session_file.cpp
  fuzz_readers.cpp
  session_reader.cpp
)
target_include_directories(symskel_fuzz_readers PUBLIC ${CMAKE_SOURCE_DIR}/core/include ${CMAKE_SOURCE_DIR}/io/include
                           ${CMAKE_SOURCE_DIR}/gui ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(symskel_fuzz_readers PUBLIC Eigen3::Eigen nanoflann::nanoflann nlohmann_json::nlohmann_json
                      Qt6::Core)
target_compile_options(symskel_fuzz_readers PUBLIC ${fuzz_flags})

# One executable per reader: the shared entry point and a one-line source naming the reader.
add_library(symskel_fuzz_main OBJECT fuzz_target.cpp)
target_link_libraries(symskel_fuzz_main PRIVATE symskel_fuzz_readers)
add_custom_target(symskel_fuzzers)
foreach(target IN LISTS SYMSKEL_FUZZ_TARGETS ITEMS session)
  set(name_source ${CMAKE_CURRENT_BINARY_DIR}/names/${target}.cpp)
  file(CONFIGURE OUTPUT ${name_source} CONTENT "extern const char* const kFuzzReader;\nconst char* const kFuzzReader = \"${target}\";\n")
  add_executable(fuzz_${target} ${name_source})
  target_link_libraries(fuzz_${target} PRIVATE symskel_fuzz_main symskel_fuzz_readers)
  target_link_options(fuzz_${target} PRIVATE ${fuzz_link_flags})
  add_dependencies(symskel_fuzzers fuzz_${target})
endforeach()
