# The Python module `symskel`: symskel/__init__.py over the native _symskel (module.cpp, pybind11). In the build
# folder it is build/python/symskel/ (PYTHONPATH=build/python); installed under lib/python3/dist-packages, where
# Debian's python3 finds it when the prefix is /usr (the .deb).
# Debian's interpreter, for which installer/packages.txt installs NumPy and pytest, before any other on the PATH
# (pyenv, a virtualenv); -DPython3_EXECUTABLE=... chooses another.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG REQUIRED)

set(SYMSKEL_PYTHON_DIR ${CMAKE_CURRENT_BINARY_DIR}/symskel)
pybind11_add_module(symskel_python MODULE module.cpp)
set_target_properties(symskel_python PROPERTIES OUTPUT_NAME _symskel LIBRARY_OUTPUT_DIRECTORY ${SYMSKEL_PYTHON_DIR})
target_link_libraries(symskel_python PRIVATE symskel::io symskel::core)
target_compile_options(symskel_python PRIVATE -Wall -Wextra)
add_custom_command(TARGET symskel_python POST_BUILD
                   COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/symskel/__init__.py
                           ${SYMSKEL_PYTHON_DIR}/__init__.py
                   VERBATIM)

set(SYMSKEL_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
    "Where the Python module goes under the install prefix")
install(TARGETS symskel_python LIBRARY DESTINATION ${SYMSKEL_PYTHON_INSTALL_DIR}/symskel COMPONENT Python)
install(FILES symskel/__init__.py DESTINATION ${SYMSKEL_PYTHON_INSTALL_DIR}/symskel COMPONENT Python)

if(SYMSKEL_BUILD_TESTS)
  # The pytest suite (python/tests), a ctest test labelled python; the bundled samples as data.
  add_test(NAME PythonModule
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(PythonModule PROPERTIES LABELS python TIMEOUT 900
                       ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};SYMSKEL_SAMPLES=${PROJECT_SOURCE_DIR}/resources/samples")
endif()
