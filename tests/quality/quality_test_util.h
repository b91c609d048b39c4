#pragma once
/// @file Shared helpers of the quality tests: seeded random grasps, analytic wrench sets,
/// Coin Clp reference LPs, and a brute-force facet enumeration for small sets.

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <ClpSimplex.hpp>
#include <CoinPackedMatrix.hpp>
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/SVD>

#include "cograsp/quality/contact.h"
#include "cograsp/quality/task.h"

namespace cograsp {
namespace test {

/// The 12 wrenches +-a e_i: co(W) is the cross-polytope {x : |x|_1 <= a}.
inline WrenchMatrix CrossPolytope(double a) {
  WrenchMatrix w = WrenchMatrix::Zero(6, 12);
  for (int i = 0; i < 6; ++i) {
    w(i, 2 * i) = a;
    w(i, 2 * i + 1) = -a;
  }
  return w;
}

/// @p num_contacts contacts on a sphere of radius 0.1 around the origin, inward normals
/// tilted by up to ~0.3 rad, friction in [0.3, 0.8], 8 edges.
inline std::vector<Contact> RandomSphereContacts(int num_contacts, std::mt19937_64* rng) {
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> mu(0.3, 0.8);
  std::vector<Contact> contacts;
  for (int i = 0; i < num_contacts; ++i) {
    Eigen::Vector3d p(gauss(*rng), gauss(*rng), gauss(*rng));
    p = 0.1 * p.normalized();
    Eigen::Vector3d tilt(gauss(*rng), gauss(*rng), gauss(*rng));
    Contact c;
    c.position = p;
    c.normal = (-p.normalized() + 0.15 * tilt).normalized();
    c.friction = mu(*rng);
    contacts.push_back(c);
  }
  return contacts;
}

/// Two hands on a 0.25 x 0.1 x 0.1 box: pairs of contacts on the +-y faces spread along x
/// (as finger pads give), mu 0.4: a structured set with many coplanar wrenches.
inline std::vector<Contact> BoxPairContacts(int num_contacts) {
  std::vector<Contact> contacts;
  for (int i = 0; i < num_contacts; ++i) {
    Contact c;
    const double side = i % 2 == 0 ? 1.0 : -1.0;
    const double x = -0.11 + 0.22 * (i / 2) / std::max(1, num_contacts / 2 - 1);
    c.position = Eigen::Vector3d(x, 0.05 * side, i % 4 < 2 ? 0.047 : 0.02);
    c.normal = Eigen::Vector3d(0, -side, 0);
    c.friction = 0.4;
    contacts.push_back(c);
  }
  return contacts;
}

/// Primitive wrenches of random sphere contacts (centre 0, R_max 0.1).
inline WrenchMatrix RandomGraspWrenches(int num_contacts, std::mt19937_64* rng) {
  WrenchFrame frame;
  frame.max_radius = 0.1;
  return PrimitiveWrenches(RandomSphereContacts(num_contacts, rng), frame);
}

/// Solves min c^T x s.t. A x = b, x >= 0 with Clp. Returns false unless proven optimal.
inline bool ClpSolveEquality(const Eigen::MatrixXd& A, const Eigen::VectorXd& b,
                             const Eigen::VectorXd& c, double* objective,
                             bool* infeasible = nullptr) {
  const int rows = static_cast<int>(A.rows());
  const int cols = static_cast<int>(A.cols());
  std::vector<int> starts(cols + 1, 0);
  std::vector<int> indices;
  std::vector<double> values;
  for (int j = 0; j < cols; ++j) {
    for (int i = 0; i < rows; ++i) {
      if (A(i, j) != 0.0) {
        indices.push_back(i);
        values.push_back(A(i, j));
      }
    }
    starts[j + 1] = static_cast<int>(indices.size());
  }
  std::vector<double> col_lower(cols, 0.0);
  std::vector<double> col_upper(cols, COIN_DBL_MAX);
  std::vector<double> row_bound(b.data(), b.data() + rows);
  std::vector<double> cost(c.data(), c.data() + cols);
  ClpSimplex model;
  model.setLogLevel(0);
  model.loadProblem(cols, rows, starts.data(), indices.data(), values.data(), col_lower.data(),
                    col_upper.data(), cost.data(), row_bound.data(), row_bound.data());
  model.primal();
  if (infeasible != nullptr) *infeasible = model.isProvenPrimalInfeasible();
  if (!model.isProvenOptimal()) return false;
  *objective = model.objectiveValue();
  return true;
}

/// t_k = max{t : W lambda = t q, 1^T lambda = 1, lambda >= 0} by Clp on exactly the
/// 7-row ray-shooting LP of DESIGN §4.3 (t free). Returns -inf when infeasible.
inline double ClpRayT(const WrenchMatrix& W, const Eigen::Matrix<double, 6, 1>& q) {
  const Eigen::Index n = W.cols();
  // Columns: lambda (n), t+ , t- (t = t+ - t-).
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(7, n + 2);
  A.topLeftCorner(6, n) = W;
  A.block(0, n, 6, 1) = -q;
  A.block(0, n + 1, 6, 1) = q;
  A.row(6).head(n).setOnes();
  Eigen::VectorXd b = Eigen::VectorXd::Zero(7);
  b(6) = 1.0;
  Eigen::VectorXd c = Eigen::VectorXd::Zero(n + 2);
  c(n) = -1.0;  // minimise -t
  c(n + 1) = 1.0;
  double objective = 0.0;
  if (!ClpSolveEquality(A, b, c, &objective)) return -std::numeric_limits<double>::infinity();
  return -objective;
}

/// rho by Clp: min_k t_k, clamped to 0.
inline double ClpRho(const WrenchMatrix& W, const Task& task) {
  double rho = std::numeric_limits<double>::infinity();
  for (Eigen::Index k = 0; k < task.vertices.cols(); ++k) {
    rho = std::min(rho, ClpRayT(W, task.vertices.col(k)));
  }
  return std::max(0.0, rho);
}

/// d_Q^+ by Clp on the LP of DESIGN §4.3.
inline double ClpDistancePlus(const WrenchMatrix& W, const Task& task) {
  const Eigen::Index n = W.cols();
  const Eigen::Index K = task.vertices.cols();
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(7, n + K);
  A.topLeftCorner(6, n) = W;
  A.topRightCorner(6, K) = -task.vertices;
  A.row(6).head(n).setOnes();
  Eigen::VectorXd b = Eigen::VectorXd::Zero(7);
  b(6) = 1.0;
  Eigen::VectorXd c = Eigen::VectorXd::Zero(n + K);
  c.tail(K).setOnes();
  double objective = std::numeric_limits<double>::quiet_NaN();
  ClpSolveEquality(A, b, c, &objective);
  return objective;
}

/// Epsilon by brute force: every 6-subset of W spanning a hyperplane with all of W on one
/// side is a facet; epsilon = min offset if 0 is strictly inside, else 0. Small W only.
inline double BruteForceEpsilon(const WrenchMatrix& W) {
  const int n = static_cast<int>(W.cols());
  std::vector<int> pick(6);
  for (int i = 0; i < 6; ++i) pick[i] = i;
  double best = std::numeric_limits<double>::infinity();
  bool any_facet = false;
  while (true) {
    // The five edge vectors from the first pick, padded with a zero row to a square
    // fixed-size matrix: same singular values (and one more, 0) and the same null
    // vector, and a square fixed-size JacobiSVD needs no QR preconditioner (a
    // dynamic-size JacobiSVD<MatrixXd> instantiates two, which cost about 25 s of
    // compile time in the sanitizer tree).
    Eigen::Matrix<double, 6, 6> diffs = Eigen::Matrix<double, 6, 6>::Zero();
    for (int r = 0; r < 5; ++r) diffs.row(r) = (W.col(pick[r + 1]) - W.col(pick[0])).transpose();
    const Eigen::JacobiSVD<Eigen::Matrix<double, 6, 6>, Eigen::NoQRPreconditioner> svd(
        diffs, Eigen::ComputeFullV);
    const Eigen::Matrix<double, 6, 1> sigma = svd.singularValues();
    if (sigma(4) > 1e-9 * sigma(0)) {
      const Eigen::VectorXd normal = svd.matrixV().col(5);
      double offset = normal.dot(W.col(pick[0]));
      const Eigen::VectorXd side = W.transpose() * normal - Eigen::VectorXd::Constant(n, offset);
      if (side.maxCoeff() <= 1e-9 || side.minCoeff() >= -1e-9) {
        if (side.maxCoeff() > 1e-9) offset = -offset;  // orient outward
        any_facet = true;
        best = std::min(best, offset);
      }
    }
    int i = 5;
    while (i >= 0 && pick[i] == n - 6 + i) --i;
    if (i < 0) break;
    ++pick[i];
    for (int j = i + 1; j < 6; ++j) pick[j] = pick[j - 1] + 1;
  }
  return any_facet && best > 1e-12 ? best : 0.0;
}

/// Relative difference |a - b| / max(1, |a|, |b|)... scaled by the larger magnitude.
inline double RelativeDifference(double a, double b) {
  const double scale = std::max({std::abs(a), std::abs(b), 1e-300});
  return std::abs(a - b) / scale;
}

}  // namespace test
}  // namespace cograsp
