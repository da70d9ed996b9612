// StopAtDeadline: a Clp event handler that stops the simplex at a deadline,
// checked after every iteration. Clp's own time limit is checked too rarely
// (tens of seconds late on a few hundred thousand columns), and a deadline
// of milliseconds needs the check per iteration.
//
//   const foa::plugins::StopAtDeadline stop(deadline);
//   simplex.passInEventHandler(&stop);  // Clp keeps a clone
//   simplex.dual();                     // status 5 when it stopped here
//
// Warnings:
//  1. The handler is cloned into the model: to lift it, pass in a default
//     ClpEventHandler.
#pragma once

#include <chrono>

#include "ClpEventHandler.hpp"

namespace foa::plugins {

class StopAtDeadline : public ClpEventHandler {
 public:
  explicit StopAtDeadline(std::chrono::steady_clock::time_point deadline) : deadline_(deadline) {}
  // 0 stops the simplex, -1 lets it go on.
  int event(Event event) override {
    if (event != endOfIteration) return -1;
    return std::chrono::steady_clock::now() >= deadline_ ? 0 : -1;
  }
  ClpEventHandler* clone() const override { return new StopAtDeadline(*this); }

 private:
  std::chrono::steady_clock::time_point deadline_;
};

}  // namespace foa::plugins
