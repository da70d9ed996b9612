// The simulated world's pieces: regions, ground truth, common random
// numbers, output folders and located YAML access.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "foa/check.h"
#include "foa/input_error.h"
#include "foa/simulation/common_random_numbers.h"
#include "foa/simulation/output_folder.h"
#include "foa/simulation/progress.h"
#include "foa/simulation/region.h"
#include "foa/simulation/trajectory.h"
#include "internal/yaml_reader.h"
#include "scratch_directory.h"

namespace foa::simulation {
namespace {

TEST(RegionTest, BoxAndDiscContainTheirEdges) {
  const Region box = Region::Box({0, 0}, {10, 5});
  EXPECT_TRUE(box.Contains({10, 5}));
  EXPECT_TRUE(box.Contains({0, 2.5}));
  EXPECT_FALSE(box.Contains({10.001, 1}));
  const Region disc = Region::Circle({1, 1}, 2);
  EXPECT_TRUE(disc.Contains({3, 1}));       // on the circle
  EXPECT_FALSE(disc.Contains({2.5, 2.5}));  // 1.5 sqrt 2 = 2.12 > 2
  EXPECT_EQ(disc.min, Vec2(-1, -1));        // the bounding box
  EXPECT_EQ(disc.max, Vec2(3, 3));
}

TEST(RegionTest, UniformPointsFillTheRegion) {
  // A box takes its first draw, scaled: (0.25, 0.5) in [0, 10] x [2, 4]
  // is (2.5, 3).
  const Region box = Region::Box({0, 2}, {10, 4});
  EXPECT_EQ(box.UniformPoint([](int, int axis) { return axis == 0 ? 0.25 : 0.5; }), Vec2(2.5, 3));
  // A disc of radius 1 rejects a corner draw (0.99, 0.99) -> (0.98, 0.98),
  // |.| = 1.39, and accepts the centre on the next attempt.
  const Region disc = Region::Circle({0, 0}, 1);
  EXPECT_EQ(disc.UniformPoint([](int attempt, int) { return attempt == 0 ? 0.99 : 0.5; }),
            Vec2(0, 0));
  // 20,000 points: the inner disc of half the area holds half of them,
  // within 5 standard errors (sqrt(0.25 / 20000) = 0.0035).
  const CommonRandomNumbers draws(9);
  int inner = 0;
  for (int i = 0; i < 20'000; ++i) {
    const Vec2 point = disc.UniformPoint(
        [&](int attempt, int axis) { return draws.Uniform(i, 0, attempt, axis); });
    ASSERT_TRUE(disc.Contains(point));
    inner += point.squaredNorm() <= 0.5;
  }
  EXPECT_NEAR(inner / 20'000.0, 0.5, 5 * 0.0035);
}

TEST(RegionTest, InvalidRegionsSayWhy) {
  std::string why;
  EXPECT_FALSE(Region::Box({0, 0}, {0, 5}).IsValid(&why));
  EXPECT_NE(why.find("min must be below max"), std::string::npos);
  EXPECT_FALSE(Region::Circle({0, 0}, 0).IsValid(&why));
  EXPECT_NE(why.find("radius"), std::string::npos);
  EXPECT_TRUE(Region::Circle({0, 0}, 1).IsValid(&why));
}

// Corners of +-1e308 are finite, the box between them 2e308 wide: no
// uniform draw min + u (max - min) is ever inside it. Such a region is not
// valid, and drawing from it is a broken precondition, not a loop without
// end.
TEST(RegionTest, ARegionWhoseSizeOverflowsIsInvalidAndDrawsNothing) {
  const Region huge = Region::Box({-1e308, -1e308}, {1e308, 1e308});
  std::string why;
  EXPECT_FALSE(huge.IsValid(&why));
  EXPECT_EQ(why, "the size overflows");
  EXPECT_FALSE(Region::Circle({0, 0}, 1e308).IsValid(&why));
  EXPECT_EQ(why, "the size overflows");
  EXPECT_THROW(huge.UniformPoint([](int, int) { return 0.5; }), InvariantError);
}

TEST(CommonRandomNumbersTest, MixBitsIsSplitMix64) {
  // SplitMix64 seeded with 0 first returns 0xe220a8397b1dcdaf: the finaliser
  // applied to 0 + the golden-ratio increment.
  EXPECT_EQ(MixBits(0), 0xe220a8397b1dcdafULL);
}

TEST(CommonRandomNumbersTest, ADrawIsAFunctionOfItsKey) {
  const CommonRandomNumbers a(7), b(7), other_seed(8);
  EXPECT_EQ(a.Normal(3, 1, 2), b.Normal(3, 1, 2));
  // Asked in another order, the same draw.
  const double later = a.Normal(9, 0, 0);
  EXPECT_EQ(a.Normal(3, 1, 2), b.Normal(3, 1, 2));
  EXPECT_EQ(later, b.Normal(9, 0, 0));
  // Any index changes it.
  const double base = a.Normal(3, 1, 2, 0);
  for (double changed : {a.Normal(4, 1, 2, 0), a.Normal(3, 2, 2, 0), a.Normal(3, 1, 3, 0),
                         a.Normal(3, 1, 2, 1), other_seed.Normal(3, 1, 2, 0)}) {
    EXPECT_NE(changed, base);
  }
}

TEST(CommonRandomNumbersTest, NormalAndUniformHaveTheirMoments) {
  // n = 200,000 draws: the sample mean of N(0, 1) has standard error
  // 1 / sqrt(n) = 0.00224, the sample variance 0.00316 (sqrt(2 / n)); the
  // uniform's mean 0.289 / sqrt(n) = 0.00065. Bounds are 5 standard errors.
  const CommonRandomNumbers noise(42);
  const int n = 200'000;
  double sum = 0, sum_squares = 0, uniform_sum = 0;
  for (int i = 0; i < n; ++i) {
    const double x = noise.Normal(i / 100, i % 100, 3);
    sum += x;
    sum_squares += x * x;
    const double u = noise.Uniform(i, 0, 0);
    ASSERT_GT(u, 0.0);
    ASSERT_LT(u, 1.0);
    uniform_sum += u;
  }
  const double mean = sum / n;
  EXPECT_NEAR(mean, 0.0, 5 * 0.00224);
  EXPECT_NEAR(sum_squares / n - mean * mean, 1.0, 5 * 0.00316);
  EXPECT_NEAR(uniform_sum / n, 0.5, 5 * 0.00065);
}

TrajectoryOptions WalkIn(const Region& region, double step_sigma) {
  TrajectoryOptions options;
  options.region = region;
  options.step_sigma = step_sigma;
  return options;
}

TEST(TrajectoryTest, RandomWalkStaysInItsRegionAndIsReproducible) {
  const TrajectoryOptions options = WalkIn(Region::Circle({0, 0}, 5), 2.0);
  const std::vector<TargetStart> starts = {{{0, 0}}, {{4.9, 0}}, {{0, -4.9}}};
  const Trajectories truth = GenerateTrajectories(options, starts, 500, 3);
  const Trajectories again = GenerateTrajectories(options, starts, 500, 3);
  const Trajectories other = GenerateTrajectories(options, starts, 500, 4);
  ASSERT_EQ(truth.num_steps(), 500);
  ASSERT_EQ(truth.num_targets(), 3);
  int moved = 0;
  for (int step = 0; step <= 500; ++step) {
    for (int target = 0; target < 3; ++target) {
      EXPECT_TRUE(options.region.Contains(truth.position(step, target)));
      EXPECT_EQ(truth.position(step, target), again.position(step, target));
      if (step > 0) moved += truth.position(step, target) != truth.position(step - 1, target);
    }
  }
  EXPECT_EQ(truth.position(0, 1), Vec2(4.9, 0));  // step 0 is the start
  EXPECT_GT(moved, 1400);  // a step is refused only when both mirror images leave
  EXPECT_NE(truth.position(500, 0), other.position(500, 0));
}

TEST(TrajectoryTest, RandomWalkStepsHaveTheStatedVariance) {
  // Far from the walls no step is mirrored: each coordinate moves by
  // N(0, 0.5^2). 4,000 steps x 2 axes: the sample variance's standard error
  // is 0.25 sqrt(2 / 8000) = 0.0040; bound 5 of them.
  const TrajectoryOptions options = WalkIn(Region::Box({-1e6, -1e6}, {1e6, 1e6}), 0.5);
  const std::vector<TargetStart> start = {{{0, 0}}};
  const Trajectories truth = GenerateTrajectories(options, start, 4000, 11);
  double sum_squares = 0;
  for (int step = 1; step <= 4000; ++step) {
    sum_squares += (truth.position(step, 0) - truth.position(step - 1, 0)).squaredNorm();
  }
  EXPECT_NEAR(sum_squares / 8000, 0.25, 5 * 0.0040);
}

TEST(TrajectoryTest, NoiselessConstantVelocityBouncesOffTheWall) {
  TrajectoryOptions options;
  options.region = Region::Box({0, 0}, {10, 10});
  options.motion = TruthMotion::kConstantVelocity;
  options.acceleration_noise = 0.0;
  const std::vector<TargetStart> start = {{{7, 5}, {1.5, 0}}};
  const Trajectories truth = GenerateTrajectories(options, start, 4, 1);
  // 7 -> 8.5 -> 10 (the wall is inside) -> 11.5 leaves, so it bounces to
  // 10 - 1.5 = 8.5 with velocity -1.5 -> 7.
  const std::vector<double> x = {7, 8.5, 10, 8.5, 7};
  for (int step = 0; step <= 4; ++step) {
    EXPECT_DOUBLE_EQ(truth.position(step, 0).x(), x[step]) << "step " << step;
    EXPECT_DOUBLE_EQ(truth.position(step, 0).y(), 5.0);
  }
}

TEST(TrajectoryTest, ConstantVelocityNoiseIsTheExactDiscretisation) {
  // One step from rest with q = 0.3, dt = 2: the position's variance per
  // axis is q dt^3 / 3 = 0.8. Over 10,000 targets x 2 axes the sample
  // variance's standard error is 0.8 sqrt(2 / 20000) = 0.008; bound 5.
  TrajectoryOptions options;
  options.region = Region::Box({-1e6, -1e6}, {1e6, 1e6});
  options.motion = TruthMotion::kConstantVelocity;
  options.acceleration_noise = 0.3;
  options.dt = 2.0;
  const std::vector<TargetStart> starts(10'000);
  const Trajectories truth = GenerateTrajectories(options, starts, 2, 5);
  double first = 0, second = 0;
  for (int target = 0; target < 10'000; ++target) {
    first += truth.position(1, target).squaredNorm();
    second += (truth.position(2, target) - truth.position(1, target)).squaredNorm();
  }
  EXPECT_NEAR(first / 20'000, 0.8, 5 * 0.008);
  // The second step is v1 dt + a n, the velocity gained in the first step
  // (variance q dt = 0.6 per axis, times dt^2 = 4) plus fresh noise
  // independent of it (variance 0.8): 2.4 + 0.8 = 3.2 per axis.
  EXPECT_NEAR(second / 20'000, 3.2, 5 * 3.2 * std::sqrt(2.0 / 20'000));
}

TEST(TrajectoryTest, AStartOutsideTheRegionIsABrokenPrecondition) {
  const TrajectoryOptions options = WalkIn(Region::Box({0, 0}, {1, 1}), 0.1);
  const std::vector<TargetStart> start = {{{2, 2}}};
  EXPECT_THROW(GenerateTrajectories(options, start, 3, 1), InvariantError);
}

class OutputFolderTest : public ::testing::Test {
 protected:
  static std::string Read(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }
  test_support::ScratchDirectory scratch_;
};

TEST_F(OutputFolderTest, WritesEveryFileIntoANewDirectory) {
  OutputFolder out;
  out.Add("a.csv", "1,2\n");
  out.Add("b.json", "{}");
  out.Add("a.csv", "3,4\n");  // replaces, keeps its place
  EXPECT_EQ(out.names(), (std::vector<std::string>{"a.csv", "b.json"}));
  EXPECT_EQ(out.contents("a.csv"), "3,4\n");
  EXPECT_THROW(out.contents("c"), std::out_of_range);
  const std::string directory = scratch_.PathOf("nested/out");
  out.Write(directory);
  EXPECT_EQ(Read(directory + "/a.csv"), "3,4\n");
  EXPECT_EQ(Read(directory + "/b.json"), "{}");
}

TEST_F(OutputFolderTest, ADirectoryThatIsAFileIsAnInputError) {
  std::ofstream(scratch_.PathOf("taken")) << "x";
  OutputFolder out;
  out.Add("a.csv", "1");
  try {
    out.Write(scratch_.PathOf("taken"));
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_EQ(error.source(), scratch_.PathOf("taken"));
    EXPECT_NE(error.message().find("cannot create the output directory"), std::string::npos);
  }
  EXPECT_EQ(Read(scratch_.PathOf("taken")), "x");
}

TEST_F(OutputFolderTest, AFileThatCannotBeWrittenLeavesEveryOtherUntouched) {
  // b.png is a directory: nothing may change, a.csv keeps its old contents
  // and no staged temporary is left behind.
  const std::string directory = scratch_.PathOf("out");
  std::filesystem::create_directories(directory + "/b.png");
  std::ofstream(directory + "/a.csv") << "old";
  OutputFolder out;
  out.Add("a.csv", "new");
  out.Add("b.png", "picture");
  try {
    out.Write(directory);
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_EQ(error.source(), directory + "/b.png");
  }
  EXPECT_EQ(Read(directory + "/a.csv"), "old");
  std::vector<std::string> entries;
  for (const auto& entry : std::filesystem::directory_iterator(directory)) {
    entries.push_back(entry.path().filename().string());
  }
  std::sort(entries.begin(), entries.end());
  EXPECT_EQ(entries, (std::vector<std::string>{"a.csv", "b.png"}));
  EXPECT_THROW(OutputFolder::CheckDirectory(directory + "/a.csv"), InputError);
  EXPECT_NO_THROW(OutputFolder::CheckDirectory(directory));
  EXPECT_NO_THROW(OutputFolder::CheckDirectory(scratch_.PathOf("not-yet")));
}

// Run in a child process (a death test): writes `out` into `directory`
// with files limited to 1 KiB, and exits 0 when that fails as a full disk
// would, with the write error.
void WriteWithFilesOfAtMostOneKilobyte(const OutputFolder& out, const std::string& directory) {
  const rlimit limit{.rlim_cur = 1024, .rlim_max = 1024};
  ::setrlimit(RLIMIT_FSIZE, &limit);
  std::signal(SIGXFSZ, SIG_IGN);  // a failed write, not a killed process
  try {
    out.Write(directory);
  } catch (const InputError& error) {
    std::exit(error.message() == "cannot write: File too large" ? 0 : 1);
  }
  std::exit(2);
}

// A file-size limit of 1 KiB stands for a full disk: writing the 64 KiB
// file fails (EFBIG, where a full disk gives ENOSPC) after the folders were
// made. The folders Write() made go again; the one that was there stays.
TEST_F(OutputFolderTest, AFullDiskLeavesNoFolderBehindThatWriteMade) {
  const std::string kept = scratch_.PathOf("kept");
  std::filesystem::create_directory(kept);
  OutputFolder out;
  out.Add("small.csv", "1");
  out.Add("big.png", std::string(1 << 16, 'x'));
  EXPECT_EXIT(WriteWithFilesOfAtMostOneKilobyte(out, kept + "/new/out"),
              ::testing::ExitedWithCode(0), "");
  EXPECT_EQ(scratch_.Entries(), std::vector<std::string>{"kept"});
  EXPECT_TRUE(std::filesystem::is_empty(kept));
}

TEST_F(OutputFolderTest, NamesArePlainFileNames) {
  OutputFolder out;
  EXPECT_THROW(out.Add("a/b.csv", ""), InvariantError);
  EXPECT_THROW(out.Add("", ""), InvariantError);
}

TEST(ProgressMeterTest, ReportsEachHundredthOnceAndTheEnd) {
  std::vector<long long> calls;
  const ProgressCallback record = [&calls](long long done, long long total) {
    EXPECT_EQ(total, 1000);
    calls.push_back(done);
  };
  ProgressMeter meter(record, 1000);
  for (int i = 0; i < 1000; ++i) meter.Advance();
  meter.Finish();
  // Every 10 units, 10 .. 990 (1000 is left to Finish): 99 calls, then 1000.
  ASSERT_EQ(calls.size(), 100u);
  EXPECT_EQ(calls.front(), 10);
  EXPECT_EQ(calls[98], 990);
  EXPECT_EQ(calls.back(), 1000);
  // Advancing by several units at once still reports each crossing once.
  calls.clear();
  ProgressMeter coarse(record, 1000);
  for (int i = 0; i < 40; ++i) coarse.Advance(25);
  EXPECT_EQ(calls.size(), 39u);                  // 25 .. 975, not 1000
  ProgressMeter silent(ProgressCallback(), 10);  // no callback: nothing to call
  silent.Advance(10);
  silent.Finish();
}

using internal::YamlReader;

// The what() of the InputError that `parse` throws.
template <typename Parse>
std::string ErrorOf(const Parse& parse) {
  try {
    parse();
  } catch (const InputError& error) {
    return error.what();
  }
  return "no error";
}

TEST(YamlReaderTest, ReadsTypedFields) {
  const YamlReader root = YamlReader::Parse(
      "steps: 20\nratio: 0.5\nname: walk\nseed: 18446744073709551615\nat: [1, -2.5]\n"
      "list: [3, 4]\nfar: .inf\n",
      "s.yaml");
  EXPECT_EQ(root.Child("steps").Integer(1, 100), 20);
  EXPECT_EQ(root.Child("ratio").Number(0, 1), 0.5);
  EXPECT_EQ(root.Child("name").Choice({"walk", "run"}), "walk");
  EXPECT_EQ(root.Child("seed").Seed(), 18446744073709551615ULL);
  EXPECT_EQ(root.Child("at").Point(), Vec2(1, -2.5));
  EXPECT_TRUE(std::isinf(root.Child("far").Number()));
  const std::vector<YamlReader> list = root.Child("list").Elements();
  ASSERT_EQ(list.size(), 2u);
  EXPECT_EQ(list[1].path(), "/list/1");
  EXPECT_EQ(list[1].Integer(0, 10), 4);
  EXPECT_FALSE(root.Find("missing").has_value());
  EXPECT_TRUE(root.Has("steps"));
}

TEST(YamlReaderTest, ErrorsNameFileLineAndField) {
  const std::string text =
      "steps: 0\n"         // line 1
      "camera:\n"          // line 2
      "  fov_deg: wide\n"  // line 3
      "  at: [1]\n"        // line 4
      "  kind: lidar\n"    // line 5
      "  colour: red\n";   // line 6
  const YamlReader root = YamlReader::Parse(text, "s.yaml");
  const YamlReader camera = root.Child("camera");
  EXPECT_EQ(ErrorOf([&] { root.Child("steps").Integer(1, 9); }),
            "s.yaml:1: /steps: must be in [1, 9], got 0");
  EXPECT_EQ(ErrorOf([&] { camera.Child("fov_deg").Number(); }),
            "s.yaml:3: /camera/fov_deg: must be a number, got 'wide'");
  EXPECT_EQ(ErrorOf([&] { camera.Child("at").Point(); }),
            "s.yaml:4: /camera/at: must be a point [x, y]");
  EXPECT_EQ(ErrorOf([&] {
              camera.Child("kind").Choice({"bearing", "range"});
            }),
            "s.yaml:5: /camera/kind: must be one of bearing, range, got 'lidar'");
  EXPECT_EQ(ErrorOf([&] {
              camera.RejectUnknownKeys({"fov_deg", "at", "kind"});
            }),
            "s.yaml:6: /camera/colour: unknown field 'colour' (known: fov_deg, at, kind)");
  // A missing key is reported at the map that lacks it.
  EXPECT_EQ(ErrorOf([&] { camera.Child("range"); }), "s.yaml:3: /camera: missing field 'range'");
  EXPECT_EQ(ErrorOf([&] { camera.Child("at").Positive(); }),
            "s.yaml:4: /camera/at: must be a number");
}

TEST(YamlReaderTest, RepeatedKeysAndNonDecimalIntegersAreErrors) {
  const YamlReader root = YamlReader::Parse("seed: 1\nsteps: 010\nhex: 0x10\nseed: 2\n", "s.yaml");
  EXPECT_EQ(ErrorOf([&] {
              root.RejectUnknownKeys({"seed", "steps", "hex"});
            }),
            "s.yaml:4: /seed: field 'seed' is given twice");
  EXPECT_EQ(root.Child("steps").Integer(0, 100), 10);  // decimal, not octal 8
  EXPECT_EQ(ErrorOf([&] { root.Child("hex").Integer(0, 100); }),
            "s.yaml:3: /hex: must be an integer (decimal digits), got '0x10'");
  EXPECT_EQ(YamlReader::Parse("n: -12\n", "s.yaml").Child("n").Integer(-20, 0), -12);
  for (const char* seed : {"-1", "18446744073709551616", "+3", "0x10", "[1]"}) {
    const YamlReader bad = YamlReader::Parse(std::string("seed: ") + seed + "\n", "s.yaml");
    EXPECT_NE(ErrorOf([&] {
                bad.Child("seed").Seed();
              }).find("s.yaml:1: /seed: must be an integer in [0, 18446744073709551615]"),
              std::string::npos)
        << seed;
  }
  // A quoted key with a newline stays on one line in the message.
  const YamlReader quoted = YamlReader::Parse("\"a\\nb\": 1\n", "s.yaml");
  EXPECT_EQ(ErrorOf([&] { quoted.RejectUnknownKeys({"c"}); }),
            "s.yaml:1: /a?b: unknown field 'a?b' (known: c)");
}

TEST(YamlReaderTest, SyntaxErrorsAndEmptyDocuments) {
  EXPECT_EQ(ErrorOf([] { YamlReader::Parse("a: 1\nb: [2\n", "bad.yaml"); }).rfind("bad.yaml:", 0),
            0u);
  EXPECT_NE(ErrorOf([] { YamlReader::Parse("a: 1\nb: [2\n", "bad.yaml"); }).find("not valid YAML"),
            std::string::npos);
  EXPECT_EQ(ErrorOf([] { YamlReader::Parse("", "e.yaml"); }), "e.yaml: empty scenario");
  // A document that starts with a flow indicator, which yaml-cpp would
  // start again for ever.
  EXPECT_EQ(ErrorOf([] { YamlReader::Parse(",\n", "c.yaml"); }),
            "c.yaml:1: not valid YAML: the parser gets no further here");
  EXPECT_EQ(ErrorOf([] { YamlReader::Parse(std::string(128, ',') + "\n", "c.yaml"); }),
            "c.yaml:1: not valid YAML: the parser gets no further here");
  // Nesting as deep as yaml-cpp's limit says so, not yaml-cpp's "bad file".
  const std::string deep = "a: " + std::string(2000, '[') + std::string(2000, ']') + "\n";
  EXPECT_EQ(ErrorOf([&] { YamlReader::Parse(deep, "d.yaml"); }),
            "d.yaml:1: nested 500 levels deep: no scenario field needs that");
  EXPECT_EQ(ErrorOf([] { YamlReader::Parse("- 1\n- 2\n", "l.yaml"); }),
            "l.yaml:1: must be a map of fields");
  // Three bytes that are not UTF-8: yaml-cpp's message holds a line break,
  // the InputError none.
  const std::string binary =
      ErrorOf([] { YamlReader::Parse(std::string("\xff\x00\n", 3), "b.yaml"); });
  EXPECT_EQ(binary.rfind("b.yaml:", 0), 0u) << binary;
  EXPECT_EQ(binary.find_first_of("\n\r"), std::string::npos) << binary;
}

}  // namespace
}  // namespace foa::simulation
