find_package(GTest REQUIRED)
include(GoogleTest)

# The checkout- and build-dependent paths live in one object (TestPaths.h says why).
add_library(hairdig_test_paths STATIC TestPaths.cpp TestPaths.h)
target_include_directories(hairdig_test_paths PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(hairdig_test_paths PRIVATE
  HAIRDIG_TEST_PATHS_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  HAIRDIG_TEST_PATHS_BINARY="$<TARGET_FILE:hairdig>"
  HAIRDIG_TEST_PATHS_GUI_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/gui"
  HAIRDIG_TEST_PATHS_GUI_BASELINE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/gui/baselines")

# hairdig_add_test(name DIR dir LIBS ...): one GoogleTest executable from every .cpp under dir
# (non-recursive), registered with CTest test by test.
function(hairdig_add_test name)
  cmake_parse_arguments(A "" "DIR" "LIBS" ${ARGN})
  file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${A_DIR}/*.cpp)
  if(NOT _srcs)
    return()
  endif()
  add_executable(${name} ${_srcs})
  target_link_libraries(${name} PRIVATE ${A_LIBS} hairdig_test_paths GTest::gtest GTest::gtest_main hairdig_warnings)
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "HAIRDIG_BINARY=$<TARGET_FILE:hairdig>")
endfunction()

hairdig_add_test(test_model DIR model LIBS hairdig_model)
hairdig_add_test(test_io DIR io LIBS hairdig_io)
hairdig_add_test(test_common DIR algorithms/common LIBS hairdig_common hairdig_synth)
hairdig_add_test(test_scene DIR algorithms/scene LIBS hairdig_scene hairdig_synth)
hairdig_add_test(test_synth DIR algorithms/synth LIBS hairdig_synth)
hairdig_add_test(test_pipeline DIR algorithms/pipeline LIBS hairdig_pipeline)
if(TARGET hairdig_capture)
  hairdig_add_test(test_capture DIR algorithms/capture LIBS hairdig_capture hairdig_synth)
endif()
if(TARGET hairdig_singleview)
  hairdig_add_test(test_singleview DIR algorithms/singleview LIBS hairdig_database hairdig_synth)
endif()
if(TARGET hairdig_braid)
  hairdig_add_test(test_braid DIR algorithms/braid LIBS hairdig_braid hairdig_synth)
endif()
if(TARGET hairdig_volume)
  hairdig_add_test(test_volume DIR algorithms/volume LIBS hairdig_volume hairdig_synth)
endif()
if(TARGET hairdig_polystrip)
  hairdig_add_test(test_polystrip DIR algorithms/polystrip LIBS hairdig_polystrip hairdig_synth)
endif()
foreach(t test_model test_io test_common test_scene test_synth test_pipeline test_capture test_braid test_singleview
          test_volume test_polystrip)
  if(TARGET ${t})
    add_dependencies(${t} hairdig)
  endif()
endforeach()

# docs/cli.md is generated from the binary's --help and --tune-list (docs/gen_cli.sh); this fails
# with a diff when the two disagree: regenerate with  bash docs/gen_cli.sh build/hairdig docs/cli.md
add_test(NAME docs_cli_matches_help
         COMMAND bash ${CMAKE_SOURCE_DIR}/docs/gen_cli.sh --check $<TARGET_FILE:hairdig> ${CMAKE_SOURCE_DIR}/docs/cli.md)

# No chapter (braid, capture, singleview, volume, polystrip) includes another chapter or the
# ground-truth generators (synth); common/ and scene/ include no chapter.
add_test(NAME layering_chapters_share_only_common COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.sh ${CMAKE_SOURCE_DIR})
add_test(NAME layering_check_catches_violations COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.sh --self-test)

# Functions a reader can hold (issue 25): no function in algorithms/, io/ or model/ over 150 lines
# (tests/lint/function_lengths.py, brace matching; run it with --top 20 for the longest).
find_program(HAIRDIG_LINT_PYTHON3 python3)
if(HAIRDIG_LINT_PYTHON3)
  add_test(NAME function_lengths_selftest
           COMMAND ${HAIRDIG_LINT_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/lint/function_lengths_test.py)
  add_test(NAME function_lengths
           COMMAND ${HAIRDIG_LINT_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/lint/function_lengths.py --max 150
                   ${CMAKE_SOURCE_DIR}/algorithms ${CMAKE_SOURCE_DIR}/io ${CMAKE_SOURCE_DIR}/model)
endif()

if(HAIRDIG_BUILD_GUI AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/gui/CMakeLists.txt)
  add_subdirectory(gui)
endif()

# Probes and parameter studies: built, not registered with CTest.
add_subdirectory(experiments)

add_subdirectory(fuzz)
add_subdirectory(blender)

if(HAIRDIG_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
