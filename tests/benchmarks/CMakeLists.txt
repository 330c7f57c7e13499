# tests/benchmarks — Google Benchmark programs (Debian libbenchmark-dev 1.7.1).
#   analyze_benchmark  Analyze() and HandleGLower() on the paper's interval case and on a
#                      1000-request interval corpus; run it directly for figures, e.g.
#                      build/analyze_benchmark --benchmark_out=bench.json
# The CTest below only proves the program runs (tiny min time); nothing asserts on timings.
find_package(benchmark REQUIRED)

# The corpus generator (library + dob-make-corpus) lives with the load test.
add_subdirectory(../load load)

add_executable(analyze_benchmark analyze_benchmark.cc)
target_link_libraries(analyze_benchmark PRIVATE dob::server dob_load_corpus benchmark::benchmark ${DOB_FAST_MALLOC})
target_compile_definitions(analyze_benchmark PRIVATE DOB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(analyze_benchmark PRIVATE ${PROJECT_SOURCE_DIR})

add_test(NAME analyze_benchmark_smoke COMMAND analyze_benchmark --benchmark_min_time=0.01
         --benchmark_filter=^BM_\(AnalyzePaper|HandlePaper|HandleCorpus|Decode|Encode|Numeric|Plots|Margins|CrossCheck|EdgeScaling/[23]/|WindowSection321/1/\))
set_tests_properties(analyze_benchmark_smoke PROPERTIES TIMEOUT 300)

# deadline_slack: how late the worst limit-sized requests answer 504 after deadlines of
# 100/500/2000 ms (docs/api.md "Limits"); a measurement, run by hand: build/deadline_slack.
add_executable(deadline_slack deadline_slack.cc)
target_link_libraries(deadline_slack PRIVATE dob::server ${DOB_FAST_MALLOC})
target_include_directories(deadline_slack PRIVATE ${PROJECT_SOURCE_DIR})

# docs/performance.md's `build/deadline_slack` runs (every input once, 20 ms deadlines: a 200 or a 504 each;
# the figures themselves are docs/performance.md's, measured, never asserted).
add_test(NAME deadline_slack_smoke COMMAND deadline_slack --deadlines 20)
set_tests_properties(deadline_slack_smoke PROPERTIES TIMEOUT 300)
