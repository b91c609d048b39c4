#include "cograsp/planning/joint_quality.h"

#include <stdexcept>

namespace cograsp {

const char* ToString(JointStatus status) {
  switch (status) {
    case JointStatus::kOk:
      return "ok";
    case JointStatus::kNotClosure:
      return "not_closure";
    case JointStatus::kCollision:
      return "collision";
  }
  return "unknown";
}

JointQuality InfeasibleQuality() {
  return {0.0, -std::numeric_limits<double>::infinity(), JointStatus::kCollision};
}

bool RanksAbove(const JointQuality& a, const JointQuality& b) {
  if (a.rho != b.rho) return a.rho > b.rho;
  return a.signed_quality > b.signed_quality;
}

std::vector<JointQuality> JointQualityOracle::EvaluateBatch(
    const std::vector<Tuple>& tuples) const {
  std::vector<JointQuality> out;
  out.reserve(tuples.size());
  for (const Tuple& t : tuples) out.push_back(Evaluate(t));
  return out;
}

double JointQualityOracle::UpperBound(const Tuple&) const {
  return std::numeric_limits<double>::infinity();
}

double JointQualityOracle::UpperBoundOfCompletions(const Tuple&, int) const {
  return std::numeric_limits<double>::infinity();
}

bool JointQualityOracle::Compatible(int, int, int, int) const { return true; }

void JointQualityOracle::UpperBoundsOfNext(const Tuple& prefix, std::vector<double>* out) const {
  const int n = SlotSize(static_cast<int>(prefix.size()));
  out->resize(static_cast<std::size_t>(n));
  Tuple t = prefix;
  t.push_back(0);
  for (int j = 0; j < n; ++j) {
    t.back() = j;
    (*out)[static_cast<std::size_t>(j)] = UpperBound(t);
  }
}

std::vector<double> JointQualityOracle::TighterUpperBounds(const std::vector<Tuple>& tuples,
                                                           double) const {
  std::vector<double> out;
  out.reserve(tuples.size());
  for (const Tuple& t : tuples) out.push_back(UpperBound(t));
  return out;
}

std::vector<double> JointQualityOracle::VertexUpperBounds(const std::vector<Tuple>& tuples) const {
  std::vector<double> out;
  out.reserve(tuples.size());
  for (const Tuple& t : tuples) out.push_back(UpperBound(t));
  return out;
}

bool JointQualityOracle::Interchangeable(int slot_a, int slot_b) const { return slot_a == slot_b; }

DenseOracle::DenseOracle(std::vector<JointQuality> single)
    : values_{std::move(single)}, single_(true) {}

DenseOracle::DenseOracle(std::vector<std::vector<JointQuality>> pairs)
    : values_(std::move(pairs)), single_(false) {
  for (const auto& row : values_) {
    if (row.size() != values_.front().size()) {
      throw std::invalid_argument("DenseOracle: rows of different lengths");
    }
  }
}

void DenseOracle::SetPairBounds(std::vector<std::vector<double>> bounds) {
  if (single_ || bounds.size() != values_.size()) {
    throw std::invalid_argument("DenseOracle: bounds shape differs from values");
  }
  bounds_ = std::move(bounds);
}

int DenseOracle::SlotSize(int slot) const {
  if (single_) return slot == 0 ? static_cast<int>(values_[0].size()) : 0;
  if (slot == 0) return static_cast<int>(values_.size());
  return values_.empty() ? 0 : static_cast<int>(values_[0].size());
}

JointQuality DenseOracle::Evaluate(const Tuple& tuple) const {
  ++evaluations_;
  if (single_) return values_[0].at(tuple.at(0));
  return values_.at(tuple.at(0)).at(tuple.at(1));
}

double DenseOracle::UpperBound(const Tuple& tuple) const {
  if (single_ || bounds_.empty() || tuple.size() != 2) {
    return JointQualityOracle::UpperBound(tuple);
  }
  return bounds_.at(tuple[0]).at(tuple[1]);
}

}  // namespace cograsp
