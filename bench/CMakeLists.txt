# Google Benchmark micro-benchmarks (SPECTRAD_BUILD_BENCH=ON). They print figures; they
# are not tests and are not run by ctest.
add_executable(spectrad_bench bench_color.cpp bench_render.cpp)
target_link_libraries(spectrad_bench PRIVATE spectrad::spectrad benchmark::benchmark benchmark::benchmark_main)
