// tests/support/eigenvalues.cpp: test::eigenvalues (tests/support/eigenvalues.hpp).
#include "support/eigenvalues.hpp"

#include <Eigen/Eigenvalues>

namespace liedyn {
namespace test {

Eigen::VectorXcd eigenvalues(const Eigen::MatrixXd& A) {
  if (A.rows() != A.cols() || A.rows() == 0) return Eigen::VectorXcd();
  const Eigen::EigenSolver<Eigen::MatrixXd> eig(A, false);
  if (eig.info() != Eigen::Success) return Eigen::VectorXcd();
  return eig.eigenvalues();
}

}  // namespace test
}  // namespace liedyn
