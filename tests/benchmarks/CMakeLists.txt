find_package(benchmark REQUIRED)

add_executable(vantage_viewspace_bench viewspace_bench.cpp)
target_link_libraries(vantage_viewspace_bench PRIVATE vantage_viewspace benchmark::benchmark)
vantage_target_warnings(vantage_viewspace_bench)
# Smoke run so the benchmark keeps building and running; figures come from full runs
# (docs/PERFORMANCE.md).
add_test(NAME bench.viewspace_smoke
         COMMAND vantage_viewspace_bench --benchmark_min_time=0.01)
set_tests_properties(bench.viewspace_smoke PROPERTIES LABELS bench TIMEOUT 120)
