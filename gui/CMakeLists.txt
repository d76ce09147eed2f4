# gui/: Qt6 Widgets + VTK rendering; the only place that links them. gui/main.cpp is the single
# `hairdig` entry point: with a subcommand it runs headless (no QApplication), without one it
# opens the main window.
set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)
find_package(Qt6 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets Concurrent)
find_package(MPI REQUIRED COMPONENTS C)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel RenderingCore RenderingOpenGL2
             RenderingFreeType InteractionStyle InteractionWidgets RenderingAnnotation FiltersSources
             FiltersCore FiltersGeneral)

file(GLOB _gui_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp)
file(GLOB _gui_hdrs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.h ${CMAKE_CURRENT_SOURCE_DIR}/*/*.h)
list(REMOVE_ITEM _gui_srcs ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
# The toolbar and panel icons (SVG, rendered by Qt's SVG icon engine: Debian package libqt6svg6).
add_library(hairdig_gui STATIC ${_gui_srcs} ${_gui_hdrs} ${CMAKE_SOURCE_DIR}/resources/icons.qrc)
target_include_directories(hairdig_gui PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(hairdig_gui PUBLIC hairdig_pipeline hairdig_synth hairdig_io Qt6::Widgets Qt6::OpenGL
                      Qt6::OpenGLWidgets ${VTK_LIBRARIES} PRIVATE Qt6::Concurrent hairdig_warnings)
vtk_module_autoinit(TARGETS hairdig_gui MODULES ${VTK_LIBRARIES})

add_executable(hairdig main.cpp)
target_link_libraries(hairdig PRIVATE hairdig_gui hairdig_pipeline hairdig_warnings)
target_compile_definitions(hairdig PRIVATE HAIRDIG_WITH_GUI=1)
set_target_properties(hairdig PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
vtk_module_autoinit(TARGETS hairdig MODULES ${VTK_LIBRARIES})
