// foa_bench's entry point: Google Benchmark's, with the processor's model
// in the context it prints first (figures compare only on one machine).
#include <benchmark/benchmark.h>

#include "runs/benchmark_timing.h"

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::AddCustomContext("processor", foa::bench::ProcessorModel());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
