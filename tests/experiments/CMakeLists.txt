# The experiments program: probes and parameter studies (the measurements behind the defaults, see
# docs/experiments.md). Built by the default build, linked like the corresponding test targets of
# tests/CMakeLists.txt, but NOT registered with CTest: run them by hand, e.g.
#   build/tests/experiments/hairdig_experiments_singleview --gtest_filter='SingleViewAccuracy.*'
# Shared helpers (HeldOutScenes.h, HeadFitError.h) stay next to the tests under tests/algorithms/.

# hairdig_add_experiment(name DIR dir LIBS ...): one GoogleTest executable from every .cpp under dir.
function(hairdig_add_experiment name)
  cmake_parse_arguments(A "" "DIR" "LIBS" ${ARGN})
  file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${A_DIR}/*.cpp)
  if(NOT _srcs)
    return()
  endif()
  add_executable(${name} ${_srcs})
  target_link_libraries(${name} PRIVATE ${A_LIBS} hairdig_test_paths GTest::gtest GTest::gtest_main hairdig_warnings)
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
  add_dependencies(${name} hairdig)
endfunction()

if(TARGET hairdig_singleview)
  hairdig_add_experiment(hairdig_experiments_singleview DIR singleview LIBS hairdig_database hairdig_synth)
endif()
if(TARGET hairdig_capture)
  hairdig_add_experiment(hairdig_experiments_capture DIR capture LIBS hairdig_capture hairdig_synth)
endif()
if(TARGET hairdig_braid)
  hairdig_add_experiment(hairdig_experiments_braid DIR braid LIBS hairdig_braid hairdig_synth)
endif()
