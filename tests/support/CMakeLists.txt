# symskel::test_support — the detection scores on seeded synthetic shapes with known symmetry, for the end-to-end
# tests; the shapes themselves are symskel::testing's (testing/), which it passes on. Needs core for its types
# (metrics read DetectionResult fields).
add_library(symskel_test_support STATIC
  src/metrics.cpp
)
add_library(symskel::test_support ALIAS symskel_test_support)
target_include_directories(symskel_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(symskel_test_support PUBLIC symskel::testing symskel::core)
target_compile_options(symskel_test_support PRIVATE -Wall -Wextra -Wpedantic)

# Its own tests check the shapes' construction and the metrics.
symskel_add_test(test_support_tests core
  synthetic_shapes_test.cpp
  metrics_test.cpp
  LIBS symskel::test_support)
