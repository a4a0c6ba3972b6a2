cmake_minimum_required(VERSION 3.25)
# C as well as CXX: Debian's VTK config needs MPI::MPI_C at generate time (../shared/notes/vtk-qt6.md).
project(SymSkel VERSION 0.1.0 DESCRIPTION "Skeleton-based intrinsic symmetry detection on point clouds"
        LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SYMSKEL_BUILD_TESTS "Build the test suite" ON)
option(SYMSKEL_FUZZ "Build the libFuzzer targets of the readers, tests/fuzz (needs clang; scripts/fuzz.sh)" OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Spectra REQUIRED)
find_package(nanoflann REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(nlohmann_json 3 REQUIRED)

add_subdirectory(version)
add_subdirectory(core)
add_subdirectory(io)
add_subdirectory(cli)
option(SYMSKEL_BUILD_STUDIO "Build symskel-studio (Qt6 + VTK 9)" ON)
if(SYMSKEL_BUILD_STUDIO)
  add_subdirectory(gui)
endif()

if(SYMSKEL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)  # tests/fuzz among them
elseif(SYMSKEL_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

include(installer/packaging.cmake)
