// End-to-end tests of `foa campaign` (docs/campaigns.md): the same outputs
// from one process, two threads and two MPI ranks; a killed run resumed to
// the same outputs; a malformed campaign refused with nothing written.
#include <signal.h>
#include <stdlib.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "foa_cli_fixture.h"

namespace foa::cli_testing {
namespace {

// 12 cells: two thresholds x two camera counts x three seeds.
constexpr char kCampaign[] =
    "name: twelve\n"
    "base: demo\n"
    "strategies: [greedy, 2-local]\n"
    "grid:\n"
    "  threshold: [0.3, 1]\n"
    "  scatter_cameras.count: [12, 20]\n"
    "  steps: [10]\n"
    "  filter.particles: [100]\n"
    "  seed: {from: 1, count: 3}\n";

// cells.csv without its last column, the seconds.
std::string WithoutSeconds(const std::string& csv) {
  std::string out;
  std::istringstream lines(csv);
  for (std::string line; std::getline(lines, line);) {
    out += line.substr(0, line.rfind(',')) + "\n";
  }
  return out;
}

class FoaCampaignTest : public FoaTest {
 protected:
  // summary.json and cells.csv (without seconds) of the run into `out`.
  std::string Outputs(const std::string& out) const {
    return ReadAll(PathOf(out + "/summary.json")) +
           WithoutSeconds(ReadAll(PathOf(out + "/cells.csv")));
  }
};

TEST_F(FoaCampaignTest, OneProcessTwoThreadsAndTwoRanksWriteTheSame) {
  const std::string campaign = Write("c.yaml", kCampaign);
  const Outcome one = Run({"campaign", campaign, "--out", PathOf("one")});
  ASSERT_EQ(one.exit_code, 0) << one.err;
  EXPECT_NE(one.out.find("12 cells (0 resumed, 0 failed) in 1 process"), std::string::npos)
      << one.out;
  const Outcome two = Run({"campaign", campaign, "--out", PathOf("two"), "--threads", "2"});
  ASSERT_EQ(two.exit_code, 0) << two.err;
  EXPECT_EQ(Outputs("one"), Outputs("two"));
  EXPECT_EQ(one.out.substr(0, one.out.find("\n\n")), two.out.substr(0, two.out.find("\n\n")));
#if FOA_HAVE_MPI
  // Tests run as root, which mpirun refuses unless told.
  setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
  setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
  // Open MPI unloads its components in MPI_Finalize and leaves allocations
  // of theirs that LeakSanitizer (scripts/test-sanitizers.sh) can name no
  // module of, so no suppression can match them: the ranks run without
  // leak checks, memory errors still end them, and the runs above check
  // the same campaign code for leaks. Without sanitizers this is unread.
  const char* asan = std::getenv("ASAN_OPTIONS");
  const std::string asan_options = asan != nullptr ? asan : "";
  setenv("ASAN_OPTIONS", (asan_options + ":detect_leaks=0").c_str(), 1);
  const Outcome ranks = Run({"campaign", campaign, "--out", PathOf("ranks"), "--json"},
                            {FOA_MPIEXEC, "-n", "2", "--oversubscribe"});
  if (asan != nullptr) {
    setenv("ASAN_OPTIONS", asan_options.c_str(), 1);
  } else {
    unsetenv("ASAN_OPTIONS");
  }
  ASSERT_EQ(ranks.exit_code, 0) << ranks.err;
  EXPECT_EQ(Outputs("one"), Outputs("ranks"));
  EXPECT_EQ(ranks.out, ReadAll(PathOf("one/summary.json")));
#else
  GTEST_SKIP() << "built without MPI: the two-rank run is not tried";
#endif
}

TEST_F(FoaCampaignTest, AKilledRunResumesToTheSameOutputs) {
  // 40 cells of about 30 ms each: killed once a few have their files.
  std::string text = kCampaign;
  text.replace(text.find("{from: 1, count: 3}"), 19, "{from: 1, count: 10}");
  text.replace(text.find("steps: [10]"), 11, "steps: [40]");
  const std::string campaign = Write("c.yaml", text);
  ASSERT_EQ(Run({"campaign", campaign, "--out", PathOf("whole")}).exit_code, 0);

  const std::string out = PathOf("killed");
  std::vector<std::string> words = {FOA_BINARY, "campaign", campaign, "--out", out};
  std::vector<char*> argv;
  for (std::string& word : words) argv.push_back(word.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, FOA_BINARY, nullptr, nullptr, argv.data(), environ), 0);
  const auto cells_done = [&] {
    std::error_code error;
    int count = 0;
    for (const auto& entry : fs::directory_iterator(out + "/cells", error)) {
      count += entry.path().extension() == ".json";
    }
    return count;
  };
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (cells_done() < 3 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  const int done = cells_done();
  ASSERT_GE(done, 3);
  ASSERT_LT(done, 40) << "the run ended before it was killed";
  EXPECT_FALSE(fs::exists(out + "/summary.json"));

  // Without --resume the cells are not run over.
  ExpectBadInput({"campaign", campaign, "--out", out}, "command line", "--out", "--resume");
  const Outcome resumed = Run({"campaign", campaign, "--out", out, "--resume", "--threads", "2"});
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.out.find("40 cells (" + std::to_string(done) + " resumed"), std::string::npos)
      << resumed.out;
  EXPECT_EQ(Outputs("whole"), Outputs("killed"));
}

TEST_F(FoaCampaignTest, AMalformedCampaignIsExitTwoWithNothingWritten) {
  std::string text = kCampaign;
  text.replace(text.find("scatter_cameras.count"), 21, "scatter_camera.count");
  const std::string campaign = Write("bad.yaml", text);
  ExpectBadInput({"campaign", campaign, "--out", PathOf("out")}, campaign + ":6",
                 "/grid/scatter_camera.count", "unknown field 'scatter_camera'");
  const std::string empty = Write("empty.yaml", "base: demo\ngrid: {}\n");
  ExpectBadInput({"campaign", empty, "--out", PathOf("out")}, empty + ":2", "/grid",
                 "at least one axis");
  EXPECT_FALSE(fs::exists(PathOf("out")));
}

TEST_F(FoaCampaignTest, AFailingCellIsReportedAndTheOthersComplete) {
  std::string text = kCampaign;
  text.replace(text.find("threshold: [0.3, 1]"), 19, "threshold: [0.3, -1]");
  const Outcome outcome = Run({"campaign", Write("c.yaml", text), "--out", PathOf("out")});
  ASSERT_EQ(outcome.exit_code, 0) << outcome.err;
  EXPECT_NE(outcome.out.find("12 cells (0 resumed, 6 failed)"), std::string::npos) << outcome.out;
  const nlohmann::json summary = nlohmann::json::parse(ReadAll(PathOf("out/summary.json")));
  EXPECT_EQ(summary["failed_cells"], 6);
  EXPECT_EQ(summary["points"][0]["strategies"]["2-local"]["mean_valid_tracks"]["n"], 3);
  EXPECT_NE(ReadAll(PathOf("out/cells.csv")).find("\"/threshold: must be"), std::string::npos);
}

TEST_F(FoaCampaignTest, APluginsStrategyRunsInEveryCell) {
  // The test plugin's "nothing" tracks no target; greedy, beside it, does.
  const std::string campaign =
      Write("c.yaml",
            "base: demo\nstrategies: [greedy, nothing]\ngrid:\n  steps: [5]\n"
            "  filter.particles: [50]\n  seed: {from: 1, count: 2}\n");
  ExpectBadInput({"campaign", campaign, "--out", PathOf("out")}, campaign, "/strategies/1",
                 "unknown strategy 'nothing'");
  const Outcome outcome = Run({"campaign", campaign, "--out", PathOf("out"), "--plugin",
                               FOA_ASSIGNER_ONLY_PLUGIN, "--json"});
  ASSERT_EQ(outcome.exit_code, 0) << outcome.err;
  const nlohmann::json tracks = outcome.Json()["points"][0]["strategies"];
  EXPECT_EQ(tracks["nothing"]["mean_valid_tracks"]["mean"], 0.0);
  EXPECT_GT(tracks["greedy"]["mean_valid_tracks"]["mean"].get<double>(), 0.0);
}

}  // namespace
}  // namespace foa::cli_testing
