#include "foa/plugins/line/line_two_approx_assigner.h"

#include "foa/plugins/line/camera_line.h"
#include "foa/plugins/line/line_assignment.h"

namespace foa::plugins {

AssignerTraits LineTwoApproxAssigner::traits() const {
  AssignerTraits traits;
  traits.supports_min_error = true;
  traits.min_error_ratio = 2.0;
  traits.needs_scene = true;
  traits.summary =
      "Table 1, Theorem 7: cameras on a line, Z / b; within 2 of the least sum and of the least "
      "max error; O(n) radix sorts (paper: O(n log n))";
  return traits;
}

std::vector<int> LineTwoApproxAssigner::Assign(const AssignmentProblem& problem,
                                               AssignmentResult* result) const {
  return AssignOnCameraLine("line-2approx", problem, result,
                            [](const CameraLine& line, AssignmentResult*) {
                              return AssignTable1(line.positions, line.depths);
                            });
}

}  // namespace foa::plugins
