cmake_minimum_required(VERSION 3.25)
# C as well as CXX: Debian's VTK config needs MPI::MPI_C at generate time.
project(SymSkel VERSION 0.1.0 DESCRIPTION "Skeleton-based intrinsic symmetry detection on point clouds"
        LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The static libraries go into the Python module (a shared object) and into users' programs: position-independent.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(SYMSKEL_BUILD_TESTS "Build the test suite" ON)
option(SYMSKEL_FUZZ "Build the libFuzzer targets of the readers, tests/fuzz (needs clang; scripts/fuzz.sh)" OFF)
# OFF only for the ThreadSanitizer build: libgomp is not instrumented, so TSan cannot see its barriers and would
# report every parallel loop as a race (scripts/sanitize.sh).
option(SYMSKEL_OPENMP "Parallelise the core's loops with OpenMP" ON)
# scripts/sanitize.sh: address = AddressSanitizer + UndefinedBehaviorSanitizer (any UB aborts), thread =
# ThreadSanitizer. Applies to every target, the tests included.
set(SYMSKEL_SANITIZE "" CACHE STRING "Sanitizer build: address (ASan + UBSan), thread (TSan) or empty")
set_property(CACHE SYMSKEL_SANITIZE PROPERTY STRINGS "" address thread)
# Sanitizer builds compile at -O1 with line tables only (-g1, all a report's stack needs), after the build type's
# flags so that these win: the whole ASan build took 47 min at RelWithDebInfo's -O2 -g and 21 min at -O1 -g1 on the
# shared 2-core machine, and the whole suite then ran in 6 min (2026-12-17).
if(SYMSKEL_SANITIZE STREQUAL "address")
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -O1 -g1)
  add_link_options(-fsanitize=address,undefined)
elseif(SYMSKEL_SANITIZE STREQUAL "thread")
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer -O1 -g1)
  add_link_options(-fsanitize=thread)
elseif(NOT SYMSKEL_SANITIZE STREQUAL "")
  message(FATAL_ERROR "SYMSKEL_SANITIZE is '${SYMSKEL_SANITIZE}'; expected address, thread or empty")
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Spectra REQUIRED)
find_package(nanoflann REQUIRED)
if(SYMSKEL_OPENMP)
  find_package(OpenMP REQUIRED COMPONENTS CXX)
endif()
find_package(nlohmann_json 3 REQUIRED)
find_package(CGAL 5.5 REQUIRED)  # core/src/skeleton_mcf.cpp; header-only
include(CGAL_Eigen3_support)
include(GNUInstallDirs)

# The libraries alone (for a program of one's own, examples/): -DSYMSKEL_BUILD_CLI=OFF -DSYMSKEL_BUILD_STUDIO=OFF
# -DSYMSKEL_BUILD_TESTS=OFF needs neither Qt, VTK nor GoogleTest.
option(SYMSKEL_BUILD_CLI "Build symskel, the command-line tool" ON)
option(SYMSKEL_BUILD_STUDIO "Build symskel-studio (Qt6 + VTK 9)" ON)
option(SYMSKEL_BUILD_PYTHON "Build the Python module symskel (python/; pybind11, NumPy)" ON)

if(SYMSKEL_BUILD_TESTS)
  enable_testing()  # before the folders that add tests (python/, examples/, tests/)
endif()

add_subdirectory(version)
add_subdirectory(core)
add_subdirectory(io)
if(SYMSKEL_BUILD_CLI OR SYMSKEL_BUILD_TESTS)  # the tests run the tool
  add_subdirectory(testing)  # the synthetic shapes of the tests, bench and sweep
  add_subdirectory(cli)
endif()
if(SYMSKEL_BUILD_STUDIO)
  add_subdirectory(gui)
endif()
if(SYMSKEL_BUILD_PYTHON)
  add_subdirectory(python)
endif()
option(SYMSKEL_BUILD_EXAMPLES "Build examples/ (programs using the libraries) in this build" ON)
if(SYMSKEL_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
include(installer/library.cmake)  # the CMake package: find_package(SymSkel) -> symskel::core, symskel::io

if(SYMSKEL_BUILD_TESTS)
  add_subdirectory(tests)  # tests/fuzz among them
elseif(SYMSKEL_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

include(installer/packaging.cmake)
