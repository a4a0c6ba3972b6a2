# symskel — the command-line executable. Links io and core (cli -> io -> core), symskel::version for
# `symskel version`, and nlohmann_json for the report of `symskel eval`.
add_executable(symskel
  main.cpp
  arguments.cpp
  console.cpp
  progress_line.cpp
  command_support.cpp
  commands/detect.cpp
  commands/eval.cpp
  commands/params.cpp
  commands/skeletonize.cpp
  commands/complete.cpp
  commands/sweep.cpp
  commands/sweep_plan.cpp
  commands/sweep_report.cpp
  commands/bench.cpp
  commands/bench_measure.cpp
  commands/bench_report.cpp
  commands/version.cpp
  report_text.cpp
)
target_include_directories(symskel PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(symskel PRIVATE symskel::io symskel::testing symskel::core symskel::version nlohmann_json::nlohmann_json)
target_compile_options(symskel PRIVATE -Wall -Wextra -Wpedantic)
install(TARGETS symskel RUNTIME DESTINATION bin)
