#pragma once
/// @file Reentrant qhull wrapper shared by epsilon and the hull-facet route. Internal.

#include <string>
#include <vector>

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

/// Epsilon by an active set of qhull hulls of subsets of W, exact (see epsilon.cc); the
/// fallback of ComputeEpsilon when the expanding polytope is not certified.
EpsilonResult EpsilonByActiveSet(const WrenchMatrix& wrenches);

/// What one expanding-polytope run did (for tests and benchmarks).
struct ExpandingPolytopeStats {
  bool flat = false;              ///< W lies within kClosureTolerance of a 5-flat.
  const char* failure = nullptr;  ///< why the construction was not certified, else null.
  int iterations = 0;             ///< points added after the initial simplex.
  int facets_created = 0;         ///< facets ever made, the removed ones included.
  int live_facets = 0;            ///< facets of the final polytope.
  int normals_orthogonalised = 0; ///< new facets whose normal the ridge formula missed.
  std::vector<int> support_set;   ///< columns of W that are its vertices.
};

/// Epsilon by an expanding polytope P = co(S), S a growing subset of W: start from a
/// simplex of seven wrenches, and while a wrench lies beyond the nearest facet of P by
/// more than 1e-10 s (s = largest wrench norm), add the farthest one (the support point
/// along that facet's normal) by beneath-beyond. Certified when the nearest facet has
/// all of W beneath it (epsilon(W) <= its offset) and the facets form a closed surface,
/// their vertices on their hyperplanes, that encloses the origin (then the ball of radius
/// the least offset is in co(W); see expanding_polytope.cc). Returns false, with *result
/// reset, when the construction cannot be certified (degenerate facet, inconsistent
/// topology, failed surface check); the
/// caller then needs another route. W within 1e-10 s of a 5-flat, or fewer than 7
/// columns: certified, not force closure.
bool EpsilonByExpandingPolytope(const WrenchMatrix& wrenches, EpsilonResult* result,
                                ExpandingPolytopeStats* stats = nullptr);

/// Numerical rank of W with relative tolerance (singular values of W W^T).
int WrenchRank(const WrenchMatrix& wrenches);

}  // namespace internal
}  // namespace cograsp
