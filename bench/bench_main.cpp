// The one main() of gaittune_bench (every bench/*.cpp only registers benchmarks).
#include <benchmark/benchmark.h>

BENCHMARK_MAIN();
