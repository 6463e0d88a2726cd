# Micro-benchmarks (Google Benchmark; not tests, ctest does not run them). Built when the
# option CHORD_BENCHMARKS is ON (default: ON if Google Benchmark is found). tools/bench/run
# runs them and the whole-run timings and prints the table of docs/performance.md.
add_executable(chord_bench_frontal bench_frontal.cpp)
target_link_libraries(chord_bench_frontal PRIVATE chord_app chord_warnings benchmark::benchmark)

add_executable(chord_bench_elements bench_elements.cpp)
target_link_libraries(chord_bench_elements PRIVATE chord_app chord_beam chord_warnings
                      benchmark::benchmark)
