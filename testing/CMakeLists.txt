# symskel::testing — seeded synthetic articulated shapes whose symmetry is known by construction. Not part of the
# installed libraries: the tests, `symskel bench` and `symskel sweep` link it.
add_library(symskel_testing STATIC
  src/synthetic_shapes.cpp
)
add_library(symskel::testing ALIAS symskel_testing)
target_include_directories(symskel_testing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(symskel_testing PUBLIC symskel::core)
target_compile_options(symskel_testing PRIVATE -Wall -Wextra -Wpedantic)
