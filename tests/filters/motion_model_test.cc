#include "foa/filters/motion_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace foa::filters {
namespace {

TEST(RandomWalkTest, HandComputedMatrices) {
  const RandomWalk walk{0.5};
  EXPECT_EQ(walk.Transition(2.0), RandomWalk::StateMatrix::Identity());
  // Q = diffusion dt I = 0.5 * 2 I.
  EXPECT_EQ(walk.ProcessNoise(2.0), RandomWalk::StateMatrix::Identity());
  EXPECT_EQ(walk.ProcessNoise(0.0), RandomWalk::StateMatrix::Zero());
}

TEST(ConstantVelocityTest, HandComputedMatrices) {
  const ConstantVelocity motion{3.0};
  // dt = 2: F = [I 2I; 0 I]; Q per axis = 3 [8/3 2; 2 2] = [8 6; 6 6].
  ConstantVelocity::StateMatrix F;
  F << 1, 0, 2, 0,  //
      0, 1, 0, 2,   //
      0, 0, 1, 0,   //
      0, 0, 0, 1;
  ConstantVelocity::StateMatrix Q;
  Q << 8, 0, 6, 0,  //
      0, 8, 0, 6,   //
      6, 0, 6, 0,   //
      0, 6, 0, 6;
  EXPECT_EQ(motion.Transition(2.0), F);
  EXPECT_TRUE(motion.ProcessNoise(2.0).isApprox(Q, 1e-15));
}

TEST(MotionModelTest, HandComputedInputGains) {
  // The random walk's input is the displacement itself, for any dt.
  EXPECT_EQ(RandomWalk{0.5}.InputGain(3.0), RandomWalk::InputMatrix::Identity());
  // dt = 2: an acceleration held for 2 s moves the position by 2^2 / 2 = 2
  // times it and the velocity by 2 times it, per axis.
  ConstantVelocity::InputMatrix G;
  G << 2, 0,  //
      0, 2,   //
      2, 0,   //
      0, 2;
  EXPECT_EQ(ConstantVelocity{3.0}.InputGain(2.0), G);
  EXPECT_EQ(ConstantVelocity{3.0}.InputGain(0.0), ConstantVelocity::InputMatrix::Zero());
}

TEST(ConstantVelocityTest, StepsCompose) {
  // The exact discretisation: two steps a and b are one step a + b,
  // F(a + b) = F(b) F(a) and Q(a + b) = F(b) Q(a) F(b)^T + Q(b).
  const ConstantVelocity motion{0.7};
  const double a = 0.3;
  const double b = 1.1;
  EXPECT_TRUE(motion.Transition(a + b).isApprox(motion.Transition(b) * motion.Transition(a)));
  const ConstantVelocity::StateMatrix composed =
      motion.Transition(b) * motion.ProcessNoise(a) * motion.Transition(b).transpose() +
      motion.ProcessNoise(b);
  EXPECT_TRUE(motion.ProcessNoise(a + b).isApprox(composed, 1e-14));
}

TEST(MotionModelTest, ValidatesNoise) {
  std::string why;
  EXPECT_TRUE(RandomWalk{0.0}.IsValid(&why));
  EXPECT_FALSE(RandomWalk{-1.0}.IsValid(&why));
  EXPECT_NE(why.find("diffusion"), std::string::npos);
  EXPECT_FALSE(ConstantVelocity{std::numeric_limits<double>::quiet_NaN()}.IsValid(&why));
  EXPECT_NE(why.find("acceleration_noise"), std::string::npos);
  EXPECT_FALSE(ConstantVelocity{std::numeric_limits<double>::infinity()}.IsValid(nullptr));
}

}  // namespace
}  // namespace foa::filters
