# symskel::io — file formats. Depends on core (one way), nlohmann_json and zlib (the PNG plots of curve_plot). The
# readers are SymSkel's own (not OpenMesh's) so that every format reports bad input the same way: file, line or
# byte, what was expected.
find_package(ZLIB REQUIRED)
add_library(symskel_io
  src/parsing.cpp
  src/cloud_io.cpp
  src/skeleton_io.cpp
  src/joint_skeleton.cpp
  src/joint_skeleton_csv.cpp
  src/output.cpp
  src/result_io.cpp
  src/labelled_cloud.cpp
  src/completed_cloud.cpp
  src/symmetry_truth.cpp
  src/curve_plot.cpp
  src/memory_limit.cpp
  src/json_support.cpp
)
add_library(symskel::io ALIAS symskel_io)
target_include_directories(symskel_io PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                            $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(symskel_io PROPERTIES EXPORT_NAME io)
target_link_libraries(symskel_io PUBLIC symskel::core PRIVATE nlohmann_json::nlohmann_json ZLIB::ZLIB)
target_compile_options(symskel_io PRIVATE -Wall -Wextra -Wpedantic)
