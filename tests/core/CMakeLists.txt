symskel_add_test(core_tests core
  isolation_test.cpp
  LIBS symskel::core)
target_compile_definitions(core_tests PRIVATE SYMSKEL_CORE_DIR="${CMAKE_SOURCE_DIR}/core")
