# symskel-studio — the Qt6 Widgets + VTK 9 workstation (gui -> io -> core). VTK is hosted in a Qt6 QOpenGLWidget
# through vtkGenericOpenGLRenderWindow, because Debian 12's VTK Qt module is built for Qt5
# (docs/studio-vtk.md).
find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets OpenGL OpenGLWidgets Concurrent Svg LinguistTools)
# An explicit component list: a bare find_package(VTK) fails on the Qt5 GUISupportQt module.
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonColor CommonTransforms RenderingCore RenderingOpenGL2 RenderingUI
  RenderingFreeType RenderingAnnotation RenderingLOD InteractionStyle InteractionWidgets FiltersCore
  FiltersSources FiltersGeneral FiltersExtraction IOImage)

set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)

# The studio's code is a static library so that the GUI tests (tests/gui) drive the very objects the executable
# runs; symskel-studio itself is main.cpp. Together they are the folder's one product target.
file(GLOB SYMSKEL_STUDIO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/panels/*.cpp)
list(REMOVE_ITEM SYMSKEL_STUDIO_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(symskel_studio STATIC ${SYMSKEL_STUDIO_SOURCES} ${CMAKE_SOURCE_DIR}/resources/studio.qrc)
target_include_directories(symskel_studio PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(symskel_studio PUBLIC symskel::io symskel::core symskel::version Qt6::Widgets Qt6::OpenGL
                      Qt6::OpenGLWidgets Qt6::Concurrent Qt6::Svg ${VTK_LIBRARIES})
target_compile_options(symskel_studio PRIVATE -Wall -Wextra)
if(SYMSKEL_SANITIZE STREQUAL "thread")
  # The thread pool's copies of a job's pointers stay uninstrumented (gui/background.h); -fno-sanitize=thread
  # also drops __SANITIZE_THREAD__, hence the definition that turns the happens-before marks on.
  set_source_files_properties(background.cpp PROPERTIES COMPILE_OPTIONS "-fno-sanitize=thread"
                                                        COMPILE_DEFINITIONS SYMSKEL_TSAN_MARKS)
endif()
vtk_module_autoinit(TARGETS symskel_studio MODULES ${VTK_LIBRARIES})

# Icons (resources/studio.qrc) are compiled into the library, so the tests see them too (MainWindow calls
# Q_INIT_RESOURCE for the .qrc, which a static library needs).
add_executable(symskel-studio main.cpp)
target_link_libraries(symskel-studio PRIVATE symskel_studio)
target_compile_options(symskel-studio PRIVATE -Wall -Wextra)

# The studio reads its translations and samples from <its folder>/../share/symskel (gui/data_folders.h). The build
# tree has the installed layout: the .qm files are made in build/share/symskel/translations and
# build/share/symskel/samples links to resources/samples, so build/gui/symskel-studio finds them as
# <prefix>/bin/symskel-studio does.
set(SYMSKEL_BUILD_SHARE ${CMAKE_BINARY_DIR}/share/symskel)
set(SYMSKEL_BUILD_SHARE ${SYMSKEL_BUILD_SHARE} PARENT_SCOPE)  # for tests/gui
set(SYMSKEL_TS_FILES ${CMAKE_SOURCE_DIR}/translations/symskel_zh_CN.ts)
set_source_files_properties(${SYMSKEL_TS_FILES} PROPERTIES OUTPUT_LOCATION ${SYMSKEL_BUILD_SHARE}/translations)
qt_add_translations(symskel_studio TS_FILES ${SYMSKEL_TS_FILES} QM_FILES_OUTPUT_VARIABLE SYMSKEL_QM_FILES)
file(MAKE_DIRECTORY ${SYMSKEL_BUILD_SHARE})
file(CREATE_LINK ${CMAKE_SOURCE_DIR}/resources/samples ${SYMSKEL_BUILD_SHARE}/samples SYMBOLIC)

install(TARGETS symskel-studio RUNTIME DESTINATION bin)
install(FILES ${SYMSKEL_QM_FILES} DESTINATION share/symskel/translations)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/resources/samples/ DESTINATION share/symskel/samples)
# Desktop integration: the menu entry, its icon (named as the entry's Icon=) and the session file type.
install(FILES ${CMAKE_SOURCE_DIR}/resources/symskel-studio.desktop DESTINATION share/applications)
install(FILES ${CMAKE_SOURCE_DIR}/resources/icons/symskel.svg DESTINATION share/icons/hicolor/scalable/apps
        RENAME symskel-studio.svg)
install(FILES ${CMAKE_SOURCE_DIR}/resources/symskel-mime.xml DESTINATION share/mime/packages RENAME symskel.xml)
