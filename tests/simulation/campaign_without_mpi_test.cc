// A campaign in a build without MPI (this test compiles the campaigns with
// FOA_HAVE_MPI 0) whose process mpirun started as one of two ranks: rank 0
// runs every cell alone, rank 1 none, and MpiNote() says how to enable MPI.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <string>

#include "foa/simulation/campaign.h"
#include "scratch_directory.h"

namespace foa::simulation {
namespace {

class LaunchedAsRank : public ::testing::Test {
 protected:
  void Launch(int rank) {
    setenv("OMPI_COMM_WORLD_SIZE", "2", 1);
    setenv("OMPI_COMM_WORLD_RANK", std::to_string(rank).c_str(), 1);
  }
  void TearDown() override {
    unsetenv("OMPI_COMM_WORLD_SIZE");
    unsetenv("OMPI_COMM_WORLD_RANK");
  }
  CampaignResult Run() {
    const CampaignFile campaign = ParseCampaignFile(
        "base: demo\nstrategies: [greedy]\ngrid:\n  steps: [3]\n  filter.particles: [50]\n"
        "  seed: {from: 1, count: 3}\n",
        "c.yaml", ".");
    CampaignOptions options;
    options.out_directory = scratch_.PathOf("out");
    return RunCampaign(campaign, options);
  }
  test_support::ScratchDirectory scratch_;
};

TEST_F(LaunchedAsRank, ZeroRunsEveryCellAloneAndSaysHowToEnableMpi) {
  EXPECT_FALSE(kBuiltWithMpi);
  EXPECT_EQ(MpiNote(), "");  // not launched yet
  Launch(0);
  EXPECT_NE(MpiNote().find("libopenmpi-dev"), std::string::npos) << MpiNote();
  const CampaignResult result = Run();
  EXPECT_TRUE(result.gathered);
  EXPECT_EQ(result.processes, 1);
  EXPECT_EQ(result.cells.size(), 3u);
  EXPECT_EQ(result.failed, 0);
}

TEST_F(LaunchedAsRank, OneRunsNoneAndWritesNothing) {
  Launch(1);
  const CampaignResult result = Run();
  EXPECT_FALSE(result.gathered);
  EXPECT_TRUE(result.cells.empty());
  EXPECT_TRUE(scratch_.Entries().empty());
}

}  // namespace
}  // namespace foa::simulation
