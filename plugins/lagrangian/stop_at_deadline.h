// StopAtDeadline: a Clp event handler that stops the simplex at a deadline,
// checked after every iteration. Clp's own time limit is checked too rarely
// (tens of seconds late on a few hundred thousand columns), and a deadline
// of milliseconds needs the check per iteration.
//
//   bool stopped = false;
//   const foa::plugins::StopAtDeadline stop(deadline, &stopped);
//   simplex.passInEventHandler(&stop);  // Clp keeps a clone
//   simplex.dual();                     // status 5 when it stopped here
//
// Warnings:
//  1. The handler is cloned into the model: to lift it, pass in a default
//     ClpEventHandler. Every clone sets the same `stopped` flag.
#pragma once

#include <chrono>

#include "ClpEventHandler.hpp"

namespace foa::plugins {

class StopAtDeadline : public ClpEventHandler {
 public:
  // `stopped`, when not null, becomes true when a solve is stopped here.
  explicit StopAtDeadline(std::chrono::steady_clock::time_point deadline, bool* stopped = nullptr)
      : deadline_(deadline), stopped_(stopped) {}
  // 0 stops the simplex, -1 lets it go on.
  int event(Event event) override {
    if (event != endOfIteration || std::chrono::steady_clock::now() < deadline_) return -1;
    if (stopped_ != nullptr) *stopped_ = true;
    return 0;
  }
  ClpEventHandler* clone() const override { return new StopAtDeadline(*this); }

 private:
  std::chrono::steady_clock::time_point deadline_;
  bool* stopped_;
};

}  // namespace foa::plugins
