// The cameras-on-a-line experiment (paper 3.2.3, Fig. 5; `foa experiment
// line`): bearing cameras on the line y = 0 track targets that random-walk
// in a box in front of them. Each step every strategy assigns a disjoint
// pair of cameras to every target from its current estimates, rated by the
// paper's Z / b ("stereo-z-over-b"), and each target's new estimate is the
// triangulation of its pair's two noisy bearings (no filter: the paper's
// direct estimator). The camera positions are known exactly.
//
// The strategies (docs/experiments.md says why these):
//  * static: the exact optimum ("exact", least total Z / b) at step 0,
//    kept for the whole run — the paper's "initially assigned each target
//    to the best available pair and kept this assignment fixed";
//  * greedy: reassigned each step by the greedy of 3.2.1 ("line-greedy":
//    the deepest target takes the longest free baseline), or, with
//    `greedy: greedy` in the scenario, by Table 3's least-error-first greedy;
//  * line-2approx: reassigned each step by Table 1 (Theorem 7).
// The assignment of step 0 is made on the true initial positions (the
// targets are known where they start); every later one on the previous
// step's estimates. A triangulation whose status is not ok keeps the
// previous estimate and counts as a fallback.
//
//   foa::simulation::LineScenario scenario =
//       foa::simulation::LoadLineScenario("scenarios/line.yaml");
//   scenario.steps = 1000;
//   foa::simulation::ExperimentResult result = foa::simulation::RunLineExperiment(scenario);
//
// LineScenario and its file: experiment_scenario.h; what every run shares
// (the record, the statistics, the outputs): experiment.h.
//
// Warnings:
//  1. The scenario must be valid (LineScenario::IsValid, a FOA_CHECK here):
//     the reader checks a file field by field as it reads it.
//  2. The exact optimum of step 0 takes about a second at the largest size
//     a scenario may have, 32 cameras and 16 targets.
#pragma once

#include "foa/simulation/experiment.h"

namespace foa::simulation {
ExperimentResult RunLineExperiment(const LineScenario& scenario,
                                   const ProgressCallback& progress = {},
                                   const StrategyChoice& strategies = {});
}  // namespace foa::simulation
