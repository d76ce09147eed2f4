# GUI tests: QtTest executables run under Xvfb (xvfb-run, Mesa llvmpipe), registered with CTest.
find_package(Qt6 REQUIRED COMPONENTS Test)

add_executable(test_gui MainWindowTest.cpp)
target_link_libraries(test_gui PRIVATE hairdig_gui Qt6::Test hairdig_warnings)
target_include_directories(test_gui PRIVATE ${CMAKE_SOURCE_DIR})
# Screenshots (viewport and whole window) are written here for inspection.
target_compile_definitions(test_gui PRIVATE HAIRDIG_GUI_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
set_target_properties(test_gui PROPERTIES AUTOMOC ON)

find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  add_test(NAME gui_first_window COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1200x24" $<TARGET_FILE:test_gui>)
else()
  add_test(NAME gui_first_window COMMAND $<TARGET_FILE:test_gui>)
endif()
set_tests_properties(gui_first_window PROPERTIES TIMEOUT 180 ENVIRONMENT "QT_QPA_PLATFORM=xcb")
