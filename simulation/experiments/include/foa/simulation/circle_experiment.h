// The range-sensors-on-a-circle experiment (paper 3.3.1, Fig. 12; `foa
// experiment circle`): robots move on pseudo-random trajectories inside a
// circle of equally spaced range sensors, and each localises itself with an
// extended Kalman filter — predicted by its noisy odometry (the true
// displacement plus Gaussian noise) as a control input, updated by the two
// ranges of the pair of sensors assigned to it; each strategy's filters are
// a FilterBank. Each step every strategy assigns the pairs on the filters'
// predictions, rated by the paper's 1 / sin theta ("range-gdop").
//
// The strategies, all starting from the exact optimum at step 0 (the
// paper's "each initiated with a globally optimal assignment"):
//  * static: that assignment, kept;
//  * greedy: Table 3's greedy, least GDOP first, reassigned each step;
//  * circle-1.42: the algorithm of 3.3 (the "circle-1.42" assigner),
//    restricted as 3.3.1 describes: "the sensor pairs assigned to every two
//    targets were chosen from the initial four sensors assigned to the
//    targets". The sensors form n groups of four a quarter turn apart
//    (sensors g, g + n, g + 2n, g + 3n of 4n); which two targets share a
//    group is fixed once, by the least-GDOP assignment that uses only
//    quarter-turn pairs on the step-0 estimates ("exact" on those
//    candidates). From step 1 the assigner runs warm-started at the pairs
//    of the step before (at step 1, that assignment), which keeps the
//    groups and starts each group's defective-region swaps from its
//    arrangement (the paper's "assign the targets arbitrarily" made "as
//    they were"), so a pair changes only when a target enters its pair's
//    defective region. Every target then sees its pair at a sine >=
//    sin(3 pi / 4) while the estimates are inside the circle (Theorem 16);
//    a step with an estimate outside, which the assigner refuses, keeps the
//    pairs of the step before.
// The metric and the assigners are looked up by name (StrategyChoice's
// registries, or the built-ins).
//
//   foa::simulation::CircleScenario scenario;      // the paper's 16 sensors, 8 robots
//   scenario.steps = 1000;
//   foa::simulation::ExperimentResult result = foa::simulation::RunCircleExperiment(scenario);
//
// CircleScenario and its file: experiment_scenario.h; what every run shares
// (the record, the statistics, the outputs): experiment.h.
//
// Warnings:
//  1. The scenario must be valid (CircleScenario::IsValid, FOA_CHECK).
//  2. The filters know the odometry, never the true motion: a robot
//     without a pair (or whose two ranges are rejected) keeps predicting on
//     odometry alone, and counts as a fallback.
#pragma once

#include "foa/simulation/experiment.h"

namespace foa::simulation {
ExperimentResult RunCircleExperiment(const CircleScenario& scenario,
                                     const ProgressCallback& progress = {},
                                     const StrategyChoice& strategies = {});
}  // namespace foa::simulation
