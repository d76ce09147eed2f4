# Google Benchmark programs (HAIRDIG_BUILD_BENCHMARKS): every <Name>Benchmark.cpp here becomes
# bench_<name> (lower case), linked with the whole pipeline. Run e.g.
#   build/tests/bench/bench_metrics --benchmark_min_time=1
find_package(benchmark REQUIRED)

file(GLOB _benchmarks CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*Benchmark.cpp)
foreach(_src ${_benchmarks})
  get_filename_component(_stem ${_src} NAME_WE)
  string(REGEX REPLACE "Benchmark$" "" _stem ${_stem})
  string(TOLOWER ${_stem} _stem)
  add_executable(bench_${_stem} ${_src})
  target_link_libraries(bench_${_stem} PRIVATE hairdig_pipeline TBB::tbb benchmark::benchmark hairdig_warnings)
  target_include_directories(bench_${_stem} PRIVATE ${CMAKE_SOURCE_DIR})
endforeach()
