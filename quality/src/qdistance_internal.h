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

}  // namespace internal
}  // namespace cograsp
