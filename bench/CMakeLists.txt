# Benchmarks and figure printers (not tests: run them by hand, see docs/performance.md).
add_executable(decas_paper_figures paper_figures.cpp)
target_link_libraries(decas_paper_figures PRIVATE decas_test_support)
if(benchmark_FOUND)
  add_executable(decas_bench_model bench_model.cpp)
  target_link_libraries(decas_bench_model PRIVATE decas_kernel decas_test_support benchmark::benchmark)
  add_executable(decas_bench_planner bench_planner.cpp)
  target_link_libraries(decas_bench_planner PRIVATE decas_planner decas_test_support benchmark::benchmark)
  target_compile_options(decas_bench_planner PRIVATE -Wall -Wextra -Wpedantic)
  add_executable(decas_bench_governor bench_governor.cpp)
  target_link_libraries(decas_bench_governor PRIVATE decas_governor benchmark::benchmark)
  target_compile_options(decas_bench_governor PRIVATE -Wall -Wextra -Wpedantic)
else()
  message(STATUS "Google Benchmark not found: decas_bench_model is not built")
endif()

# decas against the chord baseline on the same paths (docs/performance.md, "decas against
# chords"); with the simulation layer it also compares each verilated core with the model.
add_executable(decas_bench_vs_chords bench_vs_chords.cpp)
target_link_libraries(decas_bench_vs_chords PRIVATE decas_kernel decas_formats decas_analysis decas_baseline
                      decas_import decas_test_support)
target_compile_definitions(decas_bench_vs_chords PRIVATE DECAS_BENCH_EXAMPLES_DIR="${DECAS_EXAMPLES_DIR}")
target_compile_options(decas_bench_vs_chords PRIVATE -Wall -Wextra -Wpedantic)
if(TARGET decas_sim)
  target_link_libraries(decas_bench_vs_chords PRIVATE decas_sim)
  target_compile_definitions(decas_bench_vs_chords PRIVATE DECAS_BENCH_WITH_VERILATOR)
endif()

# The stepped path against the drawing, F = 0 and F = 8 (docs/algorithm.md 4.7).
add_executable(decas_bench_fraction bench_fraction.cpp)
target_link_libraries(decas_bench_fraction PRIVATE decas_kernel decas_formats decas_analysis decas_import)
target_compile_options(decas_bench_fraction PRIVATE -Wall -Wextra -Wpedantic)

# Arcs and rational NURBS: exact rational segments against cubics (docs/import.md, "Arcs").
add_executable(decas_bench_rational_arcs bench_rational_arcs.cpp)
target_link_libraries(decas_bench_rational_arcs PRIVATE decas_kernel decas_import)
target_compile_options(decas_bench_rational_arcs PRIVATE -Wall -Wextra -Wpedantic)
