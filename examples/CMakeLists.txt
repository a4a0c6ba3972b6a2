# Three programs that use SymSkel as a library. Built on their own against an installed SymSkel:
#   cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=/where/it/is/installed && cmake --build build-examples
# (scripts/check-library.sh does that in CI), or inside SymSkel's own build, where they are tests as well.
cmake_minimum_required(VERSION 3.25)
if(NOT TARGET symskel::io)  # on their own: a project of their own, SymSkel found as a package
  project(SymSkelExamples LANGUAGES C CXX)
  set(CMAKE_CXX_STANDARD 20)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  find_package(SymSkel 0.1 REQUIRED)
endif()

foreach(example detect_regions extract_skeleton complete_hole)
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE symskel::io)
endforeach()

# Inside SymSkel's build the examples are also tests, on the bundled samples (label examples).
if(SYMSKEL_BUILD_TESTS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/../resources/samples)
  set(samples ${CMAKE_CURRENT_SOURCE_DIR}/../resources/samples)
  add_test(NAME Examples.DetectRegions COMMAND detect_regions ${samples}/elephant.obj ${samples}/elephant.tgf)
  set_tests_properties(Examples.DetectRegions PROPERTIES LABELS examples
                       PASS_REGULAR_EXPRESSION "region 1: mirror of region [0-9]+, [0-9]+ samples, points [0-9]+.*confidence: estimated rate")
  add_test(NAME Examples.ExtractSkeleton COMMAND extract_skeleton ${samples}/test_animation.off test_animation.cg)
  set_tests_properties(Examples.ExtractSkeleton PROPERTIES LABELS examples
                       PASS_REGULAR_EXPRESSION "kept [a-z ]+ skeleton of [0-9]+: [0-9]+ nodes.*wrote test_animation.cg")
  add_test(NAME Examples.CompleteHole
           COMMAND complete_hole ${samples}/elephant.obj ${samples}/elephant.tgf 100 0.04 elephant_completed.ply)
  set_tests_properties(Examples.CompleteHole PROPERTIES LABELS examples
                       PASS_REGULAR_EXPRESSION "removed [1-9][0-9]* points, added [1-9][0-9]*; coverage 0\\.[1-9]")
endif()
