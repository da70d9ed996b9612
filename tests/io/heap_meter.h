// HeapMeter: the most heap bytes a piece of code holds at once, counted by
// the test binary's own operator new and delete (heap_meter.cc, linked into
// the tests that use it). A memory bound becomes an exact, repeatable
// assertion rather than a reading of the process's resident set:
//
//   const HeapMeter meter;
//   ParseInstance(text, "scene.json");
//   EXPECT_LE(meter.PeakBytes(), 3 * text.size());
//
// Warnings:
//  1. Counts what goes through operator new (every std container); a C
//     library's malloc is not seen.
//  2. One meter at a time, on one thread: the counters are process-wide.
#pragma once

#include <cstddef>

namespace foa::test_support {

class HeapMeter {
 public:
  // Starts measuring from the bytes held now.
  HeapMeter();
  // The most bytes held at once since construction, above those held then.
  std::size_t PeakBytes() const;

 private:
  std::size_t start_;
};

}  // namespace foa::test_support
