#pragma once
// Internal: the one rule by which a bound lets a search skip work.

#include <cmath>

#include "cograsp/planning/joint_quality.h"

namespace cograsp {

/// Relative slack granted to bounds against round-off in the exact values.
inline constexpr double kBoundSlack = 1e-9;

/// True when anything whose rho is at most @p bound ranks strictly below @p best.
/// Only a force-closure best can dominate: when the best has rho 0, ties are
/// decided by the signed quality, which a rho bound does not bound usefully.
inline bool CannotReach(double bound, const JointQuality& best) {
  return best.rho > 0.0 && bound < best.rho - kBoundSlack * (1.0 + best.rho);
}

/// The same rule for a scalar score (expectations): skip when bound < best - slack.
inline bool CannotReachScore(double bound, double best) {
  return best > 0.0 && bound < best - kBoundSlack * (1.0 + best);
}

}  // namespace cograsp
