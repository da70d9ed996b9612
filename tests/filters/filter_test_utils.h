// Helpers shared by the filter tests: seeded Gaussian draws and the matrix
// and chi-square facts the assertions use.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <random>

#include "foa/geometry.h"
#include "foa/testing/random_instances.h"

namespace foa::filters::testing {

// Standard normals from the same reproducible uniforms on every library.
using foa::testing::StandardNormal;

// A draw from N(mean, covariance), covariance positive definite.
template <int N>
Eigen::Matrix<double, N, 1> SampleGaussian(const Eigen::Matrix<double, N, 1>& mean,
                                           const Eigen::Matrix<double, N, N>& covariance,
                                           std::mt19937_64& rng) {
  Eigen::Matrix<double, N, 1> z;
  for (int i = 0; i < N; ++i) z[i] = StandardNormal(rng);
  return mean + Eigen::LLT<Eigen::Matrix<double, N, N>>(covariance).matrixL() * z;
}

// Exactly symmetric, finite, and no eigenvalue below -1e-12 times the
// largest: what "symmetric PSD" means for a covariance computed in doubles.
template <typename Matrix>
bool IsSymmetricPsd(const Matrix& A) {
  if (!A.allFinite() || A != A.transpose()) return false;
  const auto eigenvalues =
      Eigen::SelfAdjointEigenSolver<Matrix>(A, Eigen::EigenvaluesOnly).eigenvalues();
  return eigenvalues.minCoeff() >= -1e-12 * eigenvalues.cwiseAbs().maxCoeff();
}

// The p-quantile of the chi-square distribution with k degrees of freedom,
// by the Wilson-Hilferty cube-root normal approximation
//   k (1 - 2/(9k) + z_p sqrt(2/(9k)))^3,
// whose relative error is below 1e-3 for k >= 100 (Johnson, Kotz and
// Balakrishnan, "Continuous univariate distributions" vol. 1, chapter 18).
// z_p is passed in: 1.959964 for p = 0.975, -1.959964 for p = 0.025.
inline double ChiSquareQuantile(double k, double z_p) {
  const double a = 2.0 / (9.0 * k);
  const double c = 1.0 - a + z_p * std::sqrt(a);
  return k * c * c * c;
}

}  // namespace foa::filters::testing
