#include <cmath>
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
HullRun RobustHull(const WrenchMatrix& wrenches, HullFacets* facets) {
  static const char* const kAttempts[] = {"", "QJ", "QJ1e-9", "QJ1e-7"};
  HullRun run;
  for (const char* options : kAttempts) {
    run = RunQhull(wrenches, options, facets);
    if (run.ok) break;
  }
  return run;
}

}  // namespace

}  // namespace internal

EpsilonResult ComputeEpsilon(const WrenchMatrix& wrenches) {
  EpsilonResult result;
  if (internal::WrenchRank(wrenches) < 6 || wrenches.cols() < 7) return result;
  const internal::HullRun run = internal::RobustHull(wrenches, nullptr);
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
