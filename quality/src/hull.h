#pragma once
/// @file Reentrant qhull wrapper shared by epsilon and the hull-facet route. Internal.

#include <string>

#include "cograsp/quality/quality.h"

namespace cograsp {
namespace internal {

/// Outcome of one qhull run on the columns of a wrench matrix.
struct HullRun {
  bool ok = false;          ///< qhull finished without error.
  int exit_code = 0;        ///< qhull's exit code (qh_ERRtopology, qh_ERRprec, ...).
  double min_offset = 0.0;  ///< min_j b_j over facets (distance of 0 to the nearest facet).
  int num_facets = 0;       ///< facets of the hull.
};

/// Runs qhull with @p options (e.g. "Qt" or "QJ") on a private qhT; collects every facet
/// into @p facets when it is not null. Thread safe; never throws for qhull errors.
HullRun RunQhull(const WrenchMatrix& wrenches, const char* options, HullFacets* facets);

/// Epsilon from the full hull of W (the reference route).
EpsilonResult EpsilonByFullHull(const WrenchMatrix& wrenches);

/// Epsilon by an active set of hulls of subsets of W, exact (see epsilon.cc); the route
/// of ComputeEpsilon.
EpsilonResult EpsilonByActiveSet(const WrenchMatrix& wrenches);

/// Numerical rank of W with relative tolerance (singular values of W W^T).
int WrenchRank(const WrenchMatrix& wrenches);

}  // namespace internal
}  // namespace cograsp
