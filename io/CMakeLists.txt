# symskel::io — file formats. Depends on core (one way) and OpenMesh, nlohmann_json.
add_library(symskel_io
  src/cloud_io.cpp
  src/skeleton_io.cpp
  src/output.cpp
  src/result_io.cpp
)
add_library(symskel::io ALIAS symskel_io)
target_include_directories(symskel_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(symskel_io PUBLIC symskel::core PRIVATE OpenMeshCore nlohmann_json::nlohmann_json)
target_compile_options(symskel_io PRIVATE -Wall -Wextra -Wpedantic)
