// tests/support/eigenvalues.hpp: the eigenvalues of a real square matrix, for the tests that check
// a linearisation's or a closed loop's modes against a closed form. Eigen::EigenSolver is compiled
// once, in tests/support/eigenvalues.cpp (the liedyn_test_support library): instantiated in a test
// TU it costs about 16 s of GCC CPU per matrix size (docs/benchmarks.md#build-cost).
#pragma once

#include <Eigen/Core>

namespace liedyn {
namespace test {

/// The eigenvalues of A (any order), or an empty vector when A is not square or the QR
/// iteration does not converge.
Eigen::VectorXcd eigenvalues(const Eigen::MatrixXd& A);

}  // namespace test
}  // namespace liedyn
