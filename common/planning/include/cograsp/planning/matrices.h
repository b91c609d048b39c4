#pragma once
/// @file Full joint-quality matrices for export (CSV and heatmaps): every pair
/// of two hypothesis sets, evaluated without pruning.

#include <string>
#include <vector>

#include "cograsp/planning/joint_quality.h"
#include "cograsp/planning/worker_pool.h"

namespace cograsp {

/// A dense matrix of joint qualities; row i, column j.
struct QualityMatrix {
  int rows = 0;                      ///< N of the row agent.
  int cols = 0;                      ///< N of the column agent.
  std::vector<JointQuality> values;  ///< row-major.
  /// The entry (i, j).
  const JointQuality& at(int i, int j) const {
    return values[static_cast<std::size_t>(i) * static_cast<std::size_t>(cols) +
                  static_cast<std::size_t>(j)];
  }
};

/// Evaluates every pair (i, j) of a two-slot oracle.
QualityMatrix EvaluateAllPairs(const JointQualityOracle& oracle);

/// The largest rho of each row (0 for a row of infeasible pairs).
std::vector<double> RowMaxima(const QualityMatrix& m);

/// Writes rho (0 where infeasible) as CSV, no header, one row per line.
void WriteRhoCsv(const std::string& path, const QualityMatrix& m);

/// Writes ok / not_closure / collision as CSV.
void WriteStatusCsv(const std::string& path, const QualityMatrix& m);

}  // namespace cograsp
