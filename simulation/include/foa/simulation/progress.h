// Progress reporting for long runs (STYLE.md §6): the library calls the
// callback, the application draws the bar.
//
//   options.progress = [](long long done, long long total) { DrawBar(done, total); };
//
// Warnings:
//  1. Called from the thread that runs the simulation, at most about a
//     hundred times per run and once with done == total at the end; it must
//     be cheap and must not throw.
#pragma once

#include <functional>

namespace foa::simulation {

// `done` of `total` units (steps, usually) are finished.
using ProgressCallback = std::function<void(long long done, long long total)>;

}  // namespace foa::simulation
