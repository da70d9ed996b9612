// ProgressBar: the terminal side of foa::simulation::ProgressCallback — a
// one-line bar on stderr, redrawn in place, for runs longer than a couple
// of seconds. Nothing is drawn when stderr is not a terminal, so logs and
// tests see only the results.
//
//   ProgressBar bar("demo");
//   options.progress = bar.Callback();
//   ProgressBar cells("campaign", "cells");  // also the rate: "3.1 cells/s"
#pragma once

#include <chrono>
#include <string>

#include "foa/simulation/progress.h"

class ProgressBar {
 public:
  // With a `unit`, the bar also shows the rate in units a second, of the
  // work done since the first call (a resumed run's earlier work aside).
  explicit ProgressBar(std::string label, std::string unit = "");
  ~ProgressBar();  // ends the line if a bar was drawn

  foa::simulation::ProgressCallback Callback();

 private:
  void Draw(long long done, long long total);

  std::string label_;
  std::string unit_;
  bool enabled_;
  long long first_done_ = -1;  // `done` at the first call
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_;
};
