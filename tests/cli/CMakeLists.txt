# tests/cli: the real `symskel` binary run on the bundled sample, the shared real shapes and broken inputs.
symskel_add_test(cli_tests cli
  cli_runner.cpp
  main_test.cpp
  params_test.cpp
  detect_test.cpp
  detect_shapes_test.cpp
  skeletonize_test.cpp
  complete_test.cpp
  eval_test.cpp
  sweep_test.cpp
  bench_test.cpp
  hardening_test.cpp
  hardening_commits_test.cpp
  memory_limits_test.cpp
  LIBS symskel::io symskel::core symskel::test_support nlohmann_json::nlohmann_json)
add_dependencies(cli_tests symskel)
target_compile_definitions(cli_tests PRIVATE SYMSKEL_SAMPLES_DIR="${PROJECT_SOURCE_DIR}/resources/samples"
                           SYMSKEL_PROJECT_VERSION="${PROJECT_VERSION}"
                           SYMSKEL_PARAMETERS_DOC="${PROJECT_SOURCE_DIR}/docs/parameters.md")
