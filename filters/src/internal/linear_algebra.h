// Small dense linear algebra the filters share: symmetrising, checking and
// factoring covariance matrices.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>

namespace foa::filters::internal {

// (A + A^T) / 2: exact symmetry after a product that rounding left lopsided.
template <typename Matrix>
Matrix Symmetrized(const Matrix& A) {
  return 0.5 * (A + A.transpose());
}

// Finite, exactly symmetric, and no eigenvalue below -1e-12 times the largest
// magnitude (the rounding of a PSD matrix built by products).
template <typename Matrix>
bool IsSymmetricPsd(const Matrix& A) {
  if (!A.allFinite() || A != A.transpose()) return false;
  if (A.size() == 0) return true;
  const auto eigenvalues =
      Eigen::SelfAdjointEigenSolver<Matrix>(A, Eigen::EigenvaluesOnly).eigenvalues();
  return eigenvalues.minCoeff() >= -1e-12 * eigenvalues.cwiseAbs().maxCoeff();
}

// The eigenvalues of the symmetric A clamped at 0: the nearest PSD matrix in
// the Frobenius norm.
template <typename Matrix>
Matrix PsdProjection(const Matrix& A) {
  const Eigen::SelfAdjointEigenSolver<Matrix> eigen(Symmetrized(A));
  const Matrix V = eigen.eigenvectors();
  return Symmetrized(Matrix(V * eigen.eigenvalues().cwiseMax(0.0).asDiagonal() * V.transpose()));
}

// Some S with S S^T = A, for a symmetric PSD A: the lower Cholesky factor
// when A is positive definite, V sqrt(max(lambda, 0)) from the
// eigen-decomposition when it is only semi-definite (Q at dt = 0).
template <typename Matrix>
Matrix SquareRoot(const Matrix& A) {
  const Eigen::LLT<Matrix> cholesky(A);
  if (cholesky.info() == Eigen::Success) return cholesky.matrixL();
  const Eigen::SelfAdjointEigenSolver<Matrix> eigen(A);
  return eigen.eigenvectors() * eigen.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal();
}

}  // namespace foa::filters::internal
