# symskel::test_support — seeded synthetic shapes with known symmetry and the detection scores, for the
# end-to-end tests and `symskel eval`. Needs core for its types only (metrics read DetectionResult fields).
add_library(symskel_test_support STATIC
  src/synthetic_shapes.cpp
  src/metrics.cpp
)
add_library(symskel::test_support ALIAS symskel_test_support)
target_include_directories(symskel_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(symskel_test_support PUBLIC symskel::core)
target_compile_options(symskel_test_support PRIVATE -Wall -Wextra -Wpedantic)

# Its own tests call no core function, so they build and run while the core is still in progress.
symskel_add_test(test_support_tests core
  synthetic_shapes_test.cpp
  metrics_test.cpp
  LIBS symskel::test_support)
