// A runtime plugin of assigners alone, for the loader's and the command
// line's tests: its registration function takes only the assigner registry.
// It adds "nothing", which tracks no target, takes the parameter "echo" (a
// number >= 0, default 0) and reports it back as its figure "echo", so a
// test sees a parameter reach a plugin and the plugin's figure reach the
// output.
#include <memory>
#include <string>
#include <vector>

#include "foa/assigner.h"
#include "foa/plugin_api.h"

namespace {

class NothingAssigner : public foa::Assigner {
 public:
  explicit NothingAssigner(double echo) : echo_(echo) {}

  foa::AssignerTraits traits() const override {
    foa::AssignerTraits traits;
    traits.supports_max_tracks = true;
    traits.supports_min_error = true;
    traits.summary = "tracks nothing; reports the parameter echo as a figure (test plugin)";
    return traits;
  }

 protected:
  std::vector<int> Assign(const foa::AssignmentProblem& /*problem*/,
                          foa::AssignmentResult* result) const override {
    result->stats.figures.Set("echo", echo_);
    return {};
  }

 private:
  double echo_;
};

void RegisterAssigners(foa::AssignerRegistry& assigners) {
  assigners.Register(
      "nothing", "tracks nothing (test plugin)", {{"echo", ">= 0: the figure echo (default 0)"}},
      [](const foa::Parameters& parameters, std::string* why) -> std::unique_ptr<foa::Assigner> {
        double echo = 0.0;
        if (auto given = parameters.find("echo"); given != parameters.end()) echo = given->second;
        if (!(echo >= 0)) {
          *why = "echo must be >= 0";
          return nullptr;
        }
        return std::make_unique<NothingAssigner>(echo);
      });
}

}  // namespace

FOA_DECLARE_PLUGIN(RegisterAssigners)
