symskel_add_test(io_tests io
  parsing_test.cpp
  cloud_io_test.cpp
  skeleton_io_test.cpp
  joint_skeleton_test.cpp
  output_test.cpp
  result_io_test.cpp
  LIBS symskel::io nlohmann_json::nlohmann_json)
