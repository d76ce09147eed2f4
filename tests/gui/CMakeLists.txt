# GUI tests: QtTest classes run under Xvfb (xvfb-run, Mesa llvmpipe), registered with CTest.
# Viewport screenshots are compared with tests/gui/baselines/<name>.png; on a mismatch the
# candidate and a diff image go to the build folder (HAIRDIG_GUI_TEST_OUTPUT_DIR). Set
# HAIRDIG_UPDATE_BASELINES=1 to write the candidates as new baselines.
find_package(Qt6 REQUIRED COMPONENTS Test)

add_executable(test_gui main.cpp MainWindowTest.cpp WorkflowTest.cpp PhotoWorkflowTest.cpp BraidWorkflowTest.cpp FrameTimeBench.cpp GuiTestSupport.cpp GuiTestSupport.h)
target_link_libraries(test_gui PRIVATE hairdig_gui hairdig_test_paths Qt6::Test hairdig_warnings)
target_include_directories(test_gui PRIVATE ${CMAKE_SOURCE_DIR})
set_target_properties(test_gui PROPERTIES AUTOMOC ON)
add_dependencies(test_gui hairdig)

find_program(XVFB_RUN xvfb-run)
foreach(_class window workflow photo braid)
  if(XVFB_RUN)
    add_test(NAME gui_${_class} COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1200x24" $<TARGET_FILE:test_gui> ${_class})
  else()
    add_test(NAME gui_${_class} COMMAND $<TARGET_FILE:test_gui> ${_class})
  endif()
  set_tests_properties(gui_${_class} PROPERTIES TIMEOUT 180 ENVIRONMENT "QT_QPA_PLATFORM=xcb")
endforeach()
