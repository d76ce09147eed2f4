# Google Benchmark programs (HAIRDIG_BUILD_BENCHMARKS). Run e.g.
#   build/tests/bench/bench_metrics --benchmark_min_time=1
find_package(benchmark REQUIRED)

add_executable(bench_metrics MetricsBenchmark.cpp)
target_link_libraries(bench_metrics PRIVATE hairdig_common hairdig_synth TBB::tbb benchmark::benchmark hairdig_warnings)
target_include_directories(bench_metrics PRIVATE ${CMAKE_SOURCE_DIR})

add_executable(bench_synth SynthBenchmark.cpp)
target_link_libraries(bench_synth PRIVATE hairdig_synth benchmark::benchmark hairdig_warnings)
target_include_directories(bench_synth PRIVATE ${CMAKE_SOURCE_DIR})
