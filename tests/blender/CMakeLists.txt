# The Blender add-on (resources/blender/hairdig_import.py): its pure-Python readers under plain
# python3, and a headless Blender that imports hairdig's outputs and renders them (skipped, with
# a message, only where no blender is on PATH at test time; .ci/setup installs it).
find_program(HAIRDIG_PYTHON3 python3)
if(NOT HAIRDIG_PYTHON3)
  message(STATUS "python3 not found: the Blender add-on tests are not registered")
  return()
endif()
add_test(NAME blender_addon_readers
         COMMAND ${HAIRDIG_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_readers.py ${CMAKE_SOURCE_DIR})
set_tests_properties(blender_addon_readers PROPERTIES TIMEOUT 120 LABELS blender)
add_test(NAME blender_import
         COMMAND ${HAIRDIG_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/run_blender_test.py
                 --hairdig $<TARGET_FILE:hairdig> --source ${CMAKE_SOURCE_DIR}
                 --work ${CMAKE_CURRENT_BINARY_DIR}/blender_import)
set_tests_properties(blender_import PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77 LABELS blender)
