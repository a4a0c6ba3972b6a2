# zlib: curve_plot_test inflates the PNG it checks.
find_package(ZLIB REQUIRED)
symskel_add_test(io_tests io
  parsing_test.cpp
  cloud_io_test.cpp
  skeleton_io_test.cpp
  joint_skeleton_test.cpp
  output_test.cpp
  completed_cloud_test.cpp
  result_io_test.cpp
  symmetry_truth_test.cpp
  curve_plot_test.cpp
  memory_limit_test.cpp
  LIBS symskel::io symskel::test_support nlohmann_json::nlohmann_json ZLIB::ZLIB)
