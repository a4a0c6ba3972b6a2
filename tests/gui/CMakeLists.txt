# tests/gui: the studio's Document, panels and main window driven in-process under a real display (Xvfb when
# there is none: scripts/test.sh), plus the scripted mode of the symskel-studio binary.
find_package(Qt6 REQUIRED COMPONENTS Test)
symskel_add_test(gui_tests gui
  gui_main.cpp
  studio_fixture.cpp
  completion_panel_test.cpp
  document_test.cpp
  evaluation_panel_test.cpp
  main_window_test.cpp
  node_drag_test.cpp
  scripted_mode_test.cpp
  translation_test.cpp
  OWN_MAIN
  LIBS symskel_studio Qt6::Test)
add_dependencies(gui_tests symskel-studio)
target_compile_definitions(gui_tests PRIVATE SYMSKEL_STUDIO_PATH="$<TARGET_FILE:symskel-studio>"
                           SYMSKEL_SAMPLES_DIR="${PROJECT_SOURCE_DIR}/resources/samples"
                           SYMSKEL_TRANSLATIONS_DIR="${SYMSKEL_BUILD_SHARE}/translations"
                           SYMSKEL_PROJECT_VERSION="${PROJECT_VERSION}")

# The studio driven with a real mouse and keyboard (xdotool) under the tests' X server, the screen read back with
# xwd: the scenarios of issue 23 (another cloud, Detect without a skeleton, a slider drag, picking and measuring,
# paint-preview-accept-save-reopen-quit). Screenshots of every step go to scenario-screens/ in the build tree.
# Serial: it moves the real pointer and needs its window in front.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME StudioScenarios
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/studio_scenarios.py
                 $<TARGET_FILE:symskel-studio> ${PROJECT_SOURCE_DIR}/resources/samples
                 ${CMAKE_CURRENT_BINARY_DIR}/scenario-screens)
set_tests_properties(StudioScenarios PROPERTIES LABELS gui TIMEOUT 900 RUN_SERIAL TRUE)
