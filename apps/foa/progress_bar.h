// ProgressBar: the terminal side of foa::simulation::ProgressCallback — a
// one-line bar on stderr, redrawn in place, for runs longer than a couple
// of seconds. Nothing is drawn when stderr is not a terminal, so logs and
// tests see only the results.
//
//   ProgressBar bar("demo");
//   options.progress = bar.Callback();
#pragma once

#include <chrono>
#include <string>

#include "foa/simulation/progress.h"

class ProgressBar {
 public:
  explicit ProgressBar(std::string label);
  ~ProgressBar();  // ends the line if a bar was drawn

  foa::simulation::ProgressCallback Callback();

 private:
  void Draw(long long done, long long total);

  std::string label_;
  bool enabled_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_;
};
