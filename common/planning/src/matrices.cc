#include <algorithm>
#include "cograsp/planning/matrices.h"

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <stdexcept>

namespace cograsp {
namespace {

template <typename CellFn>
void WriteCsv(const std::string& path, const QualityMatrix& m, const CellFn& cell) {
  const std::filesystem::path p(path);
  if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path());
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot write");
  out << std::setprecision(17);
  for (int i = 0; i < m.rows; ++i) {
    for (int j = 0; j < m.cols; ++j) {
      if (j) out << ',';
      cell(out, m.at(i, j));
    }
    out << '\n';
  }
  if (!out) throw std::runtime_error(path + ": write failed");
}

}  // namespace

QualityMatrix EvaluateAllPairs(const JointQualityOracle& oracle) {
  QualityMatrix m;
  m.rows = oracle.SlotSize(0);
  m.cols = oracle.SlotSize(1);
  std::vector<Tuple> tuples;
  tuples.reserve(static_cast<std::size_t>(m.rows) * static_cast<std::size_t>(m.cols));
  for (int i = 0; i < m.rows; ++i) {
    for (int j = 0; j < m.cols; ++j) tuples.push_back({i, j});
  }
  m.values = oracle.EvaluateBatch(tuples);
  return m;
}

std::vector<double> RowMaxima(const QualityMatrix& m) {
  std::vector<double> best(static_cast<std::size_t>(m.rows), 0.0);
  for (int i = 0; i < m.rows; ++i) {
    for (int j = 0; j < m.cols; ++j) {
      best[static_cast<std::size_t>(i)] = std::max(best[static_cast<std::size_t>(i)], m.at(i, j).rho);
    }
  }
  return best;
}

void WriteRhoCsv(const std::string& path, const QualityMatrix& m) {
  WriteCsv(path, m, [](std::ostream& out, const JointQuality& q) { out << q.rho; });
}

void WriteStatusCsv(const std::string& path, const QualityMatrix& m) {
  WriteCsv(path, m, [](std::ostream& out, const JointQuality& q) { out << ToString(q.status); });
}

}  // namespace cograsp
