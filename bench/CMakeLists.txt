# Benchmarks and figure printers (not tests: run them by hand, see docs/performance.md).
add_executable(decas_paper_figures paper_figures.cpp)
target_link_libraries(decas_paper_figures PRIVATE decas_test_support)
if(benchmark_FOUND)
  add_executable(decas_bench_model bench_model.cpp)
  target_link_libraries(decas_bench_model PRIVATE decas_kernel decas_test_support benchmark::benchmark)
else()
  message(STATUS "Google Benchmark not found: decas_bench_model is not built")
endif()
