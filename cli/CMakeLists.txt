# symskel — the command-line executable. Links io and core (cli -> io -> core), and nlohmann_json for the report of
# `symskel eval`.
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
  commands/bench.cpp
)
target_include_directories(symskel PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(symskel PRIVATE symskel::io symskel::core nlohmann_json::nlohmann_json)
target_compile_definitions(symskel PRIVATE SYMSKEL_VERSION="${PROJECT_VERSION}" SYMSKEL_GIT_REVISION="${SYMSKEL_GIT_REVISION}")
target_compile_options(symskel PRIVATE -Wall -Wextra -Wpedantic)
install(TARGETS symskel RUNTIME DESTINATION bin)
