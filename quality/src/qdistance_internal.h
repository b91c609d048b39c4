#pragma once
/// @file Internals of the Q-distance LP route, for the tests and benchmarks.

#include <vector>

#include "cograsp/quality/quality.h"

namespace cograsp {
namespace internal {

/// rho_Q of each task with every distinct vertex LP solved (no vertex skipped by an upper
/// bound on its gauge): the reference route that TaskRhoLp must equal.
std::vector<double> TaskRhoAllVertices(const WrenchMatrix& wrenches,
                                       const std::vector<Task>& tasks);

/// What one TaskRhoLp call on @p tasks knows of each distinct nonzero vertex (in order of
/// first appearance): its exact gauge, or an upper bound on it (+inf: none needed), and how
/// many of the bounds came without an LP (from the exact gauges, gauge being sublinear).
struct VertexGauges {
  std::vector<Eigen::Matrix<double, 6, 1>> vertices;
  std::vector<double> gauges;
  std::vector<char> exact;
  long derived = 0;
  long bound_lps = 0;
};
VertexGauges TaskVertexGauges(const WrenchMatrix& wrenches, const std::vector<Task>& tasks);

}  // namespace internal
}  // namespace cograsp
