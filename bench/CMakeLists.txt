# Google Benchmark of the analytic model's hot functions: D, C, G of
# seed 000 (A1)-(A3), the floating 7x7 model, and the rigid impact map of
# seed 002 §2.2. Run: build/fivelink_model_bench [--benchmark_format=json]
add_executable(fivelink_model_bench model_bench.cc)
fivelink_sanitizer_options(fivelink_model_bench)
target_link_libraries(fivelink_model_bench PRIVATE fivelink_model benchmark::benchmark
                      benchmark::benchmark_main)
target_include_directories(fivelink_model_bench PRIVATE ${CMAKE_SOURCE_DIR}/src)
