// Writes a random explicit instance of the benchmark family (see
// assigners_bench.cc) as JSON, for measuring `foa solve` end to end:
//
//   build/bin/foa_make_instance 5264 > big.json     # about 10^6 candidates
//   /usr/bin/time -v build/bin/foa solve big.json --out /dev/null
#include <cstdio>
#include <cstdlib>
#include <string>

#include "foa/testing/random_instances.h"

int main(int argc, char** argv) {
  if (argc != 2 && argc != 3) {
    std::fprintf(stderr, "usage: foa_make_instance NUM_TARGETS [SEED] > instance.json\n");
    return 2;
  }
  const int num_targets = std::atoi(argv[1]);
  const unsigned long long seed = argc == 3 ? std::strtoull(argv[2], nullptr, 10) : 1;
  if (num_targets < 1) {
    std::fprintf(stderr, "foa_make_instance: NUM_TARGETS must be a positive integer\n");
    return 2;
  }
  const foa::CandidateSet candidates =
      foa::testing::NearestSensorCandidates(num_targets, /*nearest=*/20, seed);
  std::printf("{\"num_sensors\": %d, \"num_targets\": %d, \"tracks\": [", candidates.num_sensors(),
              candidates.num_targets());
  for (int id = 0; id < candidates.size(); ++id) {
    const foa::CandidateTrack& t = candidates[id];
    std::printf("%s[%d, %d, %d, %.17g]", id == 0 ? "" : ",\n", t.sensor_a, t.sensor_b, t.target,
                t.error);
  }
  std::printf("]}\n");
  return 0;
}
