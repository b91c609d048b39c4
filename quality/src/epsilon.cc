#include <cmath>
#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <limits>
#include <vector>

#include <Eigen/SVD>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include "cograsp/quality/quality.h"
#include "hull.h"

namespace cograsp {
namespace internal {

namespace {

// qhull's messages go to /dev/null (stdio streams lock internally, so one shared
// stream is safe for concurrent use).
FILE* QhullSink() {
  static FILE* sink = std::fopen("/dev/null", "w");
  return sink;
}

}  // namespace

int WrenchRank(const WrenchMatrix& wrenches) {
  if (wrenches.cols() == 0) return 0;
  const Eigen::Matrix<double, 6, 6> gram = wrenches * wrenches.transpose();
  const Eigen::JacobiSVD<Eigen::Matrix<double, 6, 6>> svd(gram);
  const Eigen::Matrix<double, 6, 1> s = svd.singularValues();
  // Singular values of W are the square roots of those of W W^T.
  const double largest = std::sqrt(s(0));
  int rank = 0;
  for (int i = 0; i < 6; ++i) {
    if (std::sqrt(std::max(0.0, s(i))) > 1e-9 * largest) ++rank;
  }
  return largest > 0.0 ? rank : 0;
}

HullRun RunQhull(const WrenchMatrix& wrenches, const char* options, HullFacets* facets) {
  HullRun run;
  const int num_points = static_cast<int>(wrenches.cols());
  std::vector<coordT> points(wrenches.data(), wrenches.data() + 6 * num_points);
  std::string command = std::string("qhull ") + options;
  qhT qh_storage;
  qhT* qh = &qh_storage;
  FILE* sink = QhullSink();
  qh_zero(qh, sink);
  run.exit_code = qh_new_qhull(qh, 6, num_points, points.data(), False, &command[0],
                               nullptr, sink);
  if (run.exit_code == qh_ERRnone) {
    run.ok = true;
    run.min_offset = std::numeric_limits<double>::infinity();
    std::vector<double> normals;
    std::vector<double> offsets;
    facetT* facet;
    FORALLfacets {
      // Hyperplane n^T x + offset = 0 with unit outward n: b = -offset.
      const double b = -facet->offset;
      run.min_offset = std::min(run.min_offset, b);
      ++run.num_facets;
      if (facets != nullptr) {
        normals.insert(normals.end(), facet->normal, facet->normal + 6);
        offsets.push_back(b);
      }
    }
    if (facets != nullptr) {
      facets->normals = Eigen::Map<const Eigen::Matrix<double, 6, Eigen::Dynamic>>(
          normals.data(), 6, run.num_facets);
      facets->offsets = Eigen::Map<const Eigen::VectorXd>(offsets.data(), run.num_facets);
      facets->full_dimensional = true;
    }
  }
  qh_freeqhull(qh, !qh_ALL);
  int current_long = 0;
  int total_long = 0;
  qh_memfreeshort(qh, &current_long, &total_long);
  return run;
}

namespace {

// Exact first (qhull's default merging for 6-D: Qx C-0), then joggled with
// increasing joggle: qhull's topology and precision errors on structured sets.
HullRun RobustHull(const WrenchMatrix& wrenches, HullFacets* facets, int* attempt = nullptr) {
  static const char* const kAttempts[] = {"", "QJ", "QJ1e-9", "QJ1e-7", "QJ1e-5"};
  constexpr int kNumAttempts = sizeof(kAttempts) / sizeof(kAttempts[0]);
  HullRun run;
  for (int a = attempt != nullptr ? *attempt : 0; a < kNumAttempts; ++a) {
    run = RunQhull(wrenches, kAttempts[a], facets);
    if (run.ok) {
      if (attempt != nullptr) *attempt = a;
      break;
    }
  }
  return run;
}

}  // namespace

}  // namespace internal

namespace internal {

EpsilonResult EpsilonByFullHull(const WrenchMatrix& wrenches) {
  EpsilonResult result;
  if (WrenchRank(wrenches) < 6 || wrenches.cols() < 7) return result;
  const HullRun run = RobustHull(wrenches, nullptr);
  if (!run.ok) {
    throw std::runtime_error("ComputeEpsilon: qhull failed on a full-rank wrench set (exit " +
                             std::to_string(run.exit_code) + ")");
  }
  const double scale = wrenches.colwise().norm().maxCoeff();
  if (run.min_offset > kClosureTolerance * scale) {
    result.force_closure = true;
    result.epsilon = run.min_offset;
  }
  return result;
}

namespace {

// Unit directions +-e_i and the 64 diagonals (+-1, ..., +-1)/sqrt(6): their extreme
// wrenches seed the active set.
const Eigen::Matrix<double, 6, Eigen::Dynamic>& SeedDirections() {
  static const Eigen::Matrix<double, 6, Eigen::Dynamic> directions = [] {
    Eigen::Matrix<double, 6, Eigen::Dynamic> d(6, 12 + 64);
    d.setZero();
    for (int i = 0; i < 6; ++i) {
      d(i, 2 * i) = 1.0;
      d(i, 2 * i + 1) = -1.0;
    }
    for (int s = 0; s < 64; ++s) {
      for (int i = 0; i < 6; ++i) d(i, 12 + s) = ((s >> i) & 1 ? -1.0 : 1.0) / std::sqrt(6.0);
    }
    return d;
  }();
  return directions;
}

WrenchMatrix Columns(const WrenchMatrix& wrenches, const std::vector<int>& indices) {
  WrenchMatrix subset(6, static_cast<Eigen::Index>(indices.size()));
  for (std::size_t k = 0; k < indices.size(); ++k) subset.col(k) = wrenches.col(indices[k]);
  return subset;
}

// Facets checked against all of W per round (each adds its worst violator).
constexpr int kFacetsCheckedPerRound = 24;

}  // namespace

// Active-set epsilon: the hull of a subset S of W. Its nearest facet (offset b, normal u)
// gives eps(W) >= eps(S) = b (co S is inside co W); if no wrench of W lies beyond that facet,
// h_W(u) = b is also an upper bound, so eps(W) = b exactly. Otherwise the violators join S.
// The same test with b <= 0 proves that 0 is not strictly inside co(W).
EpsilonResult EpsilonByActiveSet(const WrenchMatrix& wrenches) {
  EpsilonResult result;
  const int n = static_cast<int>(wrenches.cols());
  if (n < 7 || WrenchRank(wrenches) < 6) return result;
  const double scale = wrenches.colwise().norm().maxCoeff();
  const double violation_tol = 1e-10 * scale;
  std::vector<bool> in_set(n, false);
  std::vector<int> subset;
  auto add = [&](Eigen::Index i) {
    if (!in_set[i]) {
      in_set[i] = true;
      subset.push_back(static_cast<int>(i));
    }
  };
  // Seeds: the extreme wrenches along +-e_i, and along the diagonals too if those few
  // do not span R^6.
  const Eigen::MatrixXd seeds = SeedDirections().transpose() * wrenches;
  for (Eigen::Index d = 0; d < seeds.rows(); ++d) {
    if (d == 12 && subset.size() >= 7 && WrenchRank(Columns(wrenches, subset)) == 6) break;
    Eigen::Index best = 0;
    seeds.row(d).maxCoeff(&best);
    add(best);
  }
  HullFacets facets;
  int attempt = 0;  // once exact qhull failed on a subset, later rounds start joggled
  while (static_cast<int>(subset.size()) < n) {
    const WrenchMatrix S = Columns(wrenches, subset);
    if (S.cols() < 7 || WrenchRank(S) < 6) return EpsilonByFullHull(wrenches);
    const HullRun run = RobustHull(S, &facets, &attempt);
    if (!run.ok) return EpsilonByFullHull(wrenches);
    std::vector<int> order(facets.offsets.size());
    for (std::size_t j = 0; j < order.size(); ++j) order[j] = static_cast<int>(j);
    const int checked = std::min<int>(kFacetsCheckedPerRound, static_cast<int>(order.size()));
    std::partial_sort(order.begin(), order.begin() + checked, order.end(),
                      [&](int a, int b) { return facets.offsets(a) < facets.offsets(b); });
    bool nearest_supports_w = false;
    const std::size_t size_before = subset.size();
    for (int c = 0; c < checked; ++c) {
      const int j = order[c];
      const Eigen::VectorXd reach = wrenches.transpose() * facets.normals.col(j);
      Eigen::Index worst = 0;
      const double h = reach.maxCoeff(&worst);
      if (h <= facets.offsets(j) + violation_tol) {
        if (c == 0) nearest_supports_w = true;
        continue;
      }
      add(worst);
    }
    if (nearest_supports_w) {
      const double b = facets.offsets(order[0]);
      if (b > kClosureTolerance * scale) {
        result.force_closure = true;
        result.epsilon = b;
      }
      return result;
    }
    // A joggled subset hull can have facets that points of the subset itself
    // exceed; then no new point is added and the loop would repeat forever.
    if (subset.size() == size_before) return EpsilonByFullHull(wrenches);
  }
  return EpsilonByFullHull(wrenches);  // S grew to all of W
}

}  // namespace internal

EpsilonResult ComputeEpsilon(const WrenchMatrix& wrenches) {
  EpsilonResult result;
  if (internal::EpsilonByExpandingPolytope(wrenches, &result)) return result;
  return internal::EpsilonByActiveSet(wrenches);
}

HullFacets ComputeHullFacets(const WrenchMatrix& wrenches) {
  HullFacets hull;
  hull.normals.resize(6, 0);
  if (internal::WrenchRank(wrenches) < 6 || wrenches.cols() < 7) return hull;
  const internal::HullRun run = internal::RobustHull(wrenches, &hull);
  if (!run.ok) {
    throw std::runtime_error("ComputeHullFacets: qhull failed on a full-rank wrench set (exit " +
                             std::to_string(run.exit_code) + ")");
  }
  return hull;
}

}  // namespace cograsp
