// Strategies of DESIGN §6 on small hand-made oracles with known answers.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>

#include "cograsp/planning/strategy.h"
#include "de_reference.h"

namespace cograsp {
namespace {

JointQuality Ok(double rho) { return {rho, rho, JointStatus::kOk}; }
JointQuality Open(double signed_quality) { return {0.0, signed_quality, JointStatus::kNotClosure}; }

std::vector<std::vector<JointQuality>> Matrix(const std::vector<std::vector<double>>& rho) {
  std::vector<std::vector<JointQuality>> m;
  for (const auto& row : rho) {
    m.emplace_back();
    for (double v : row) m.back().push_back(v > 0 ? Ok(v) : Open(-1.0));
  }
  return m;
}

TEST(ArgMaxTuple, PicksTheLargestPair) {
  DenseOracle q(Matrix({{0.1, 0.2, 0.0}, {0.3, 0.05, 0.9}, {0.4, 0.0, 0.2}}));
  const TupleChoice c = ArgMaxTuple(q, 2);
  EXPECT_EQ(c.tuple, (Tuple{1, 2}));
  EXPECT_DOUBLE_EQ(c.quality.rho, 0.9);
  EXPECT_EQ(c.candidates, 9);
}

TEST(ArgMaxTuple, TiesGoToSignedQualityThenLowerIndex) {
  // No closure anywhere: the signed quality (closest to closure) decides.
  DenseOracle open({Open(-0.5), Open(-0.1), InfeasibleQuality(), Open(-0.1)});
  EXPECT_EQ(ArgMaxTuple(open, 1).tuple, (Tuple{1}));
  // Equal in everything: the lower index.
  DenseOracle equal(Matrix({{0.0, 0.7}, {0.7, 0.7}}));
  EXPECT_EQ(ArgMaxTuple(equal, 2).tuple, (Tuple{0, 1}));
  // A collision never beats a feasible non-closure grasp.
  DenseOracle collide({InfeasibleQuality(), Open(-3.0)});
  EXPECT_EQ(ArgMaxTuple(collide, 1).tuple, (Tuple{1}));
}

TEST(ChooseByExpectation, DaMaximisesTheRowMean) {
  // Row 0 has the single best entry, row 1 the best mean.
  DenseOracle q(Matrix({{1.0, 0.0, 0.0}, {0.5, 0.5, 0.4}, {0.2, 0.2, 0.2}}));
  ExpectationOptions o;
  o.model = FutureModel::kUniform;
  const ExpectationChoice c = ChooseByExpectation(q, 1, o);
  EXPECT_EQ(c.index, 1);
  EXPECT_NEAR(c.expected_quality, 1.4 / 3.0, 1e-15);
  EXPECT_TRUE(c.exact);
}

TEST(ChooseByExpectation, DeWeighsTheRankingGeometrically) {
  // P_S = 0.5: weights 1/2, 1/4, 1/8 on each row sorted in decreasing order.
  // Row 0: 0.5*1.0 = 0.5.  Row 1: 0.5*0.6 + 0.25*0.6 + 0.125*0.6 = 0.525.
  DenseOracle q(Matrix({{1.0, 0.0, 0.0}, {0.6, 0.6, 0.6}}));
  ExpectationOptions o;
  o.model = FutureModel::kGeometric;
  o.success_probability = 0.5;
  ExpectationChoice c = ChooseByExpectation(q, 1, o);
  EXPECT_EQ(c.index, 1);
  EXPECT_NEAR(c.expected_quality, 0.525, 1e-15);
  // P_S = 1: the later agent surely gets its best: max of each row decides.
  o.success_probability = 1.0;
  c = ChooseByExpectation(q, 1, o);
  EXPECT_EQ(c.index, 0);
  EXPECT_DOUBLE_EQ(c.expected_quality, 1.0);
}

TEST(ChooseByExpectation, ExpectedGeometricByHand) {
  EXPECT_NEAR(ExpectedGeometric({0.2, 0.8, 0.4}, 0.25), 0.25 * 0.8 + 0.1875 * 0.4 + 0.140625 * 0.2,
              1e-15);
}

TEST(ChooseByExpectation, RejectsBadProbability) {
  DenseOracle q(Matrix({{1.0}}));
  ExpectationOptions o;
  o.success_probability = 0.0;
  EXPECT_THROW(ChooseByExpectation(q, 1, o), std::invalid_argument);
  o.success_probability = 1.5;
  EXPECT_THROW(ChooseByExpectation(q, 1, o), std::invalid_argument);
}

TEST(PostPlanner, LastAgentBestRespondsWhateverTheMethod) {
  DenseOracle row({Ok(0.1), Ok(0.3), Ok(0.2)});
  for (Method m : {Method::kDI, Method::kDA, Method::kDE}) {
    PostPlanningProblem p;
    p.oracle = &row;
    p.later_agents = 0;
    const auto planner = MakePostPlanner(m);
    EXPECT_EQ(planner->name(), ToString(m));
    EXPECT_EQ(planner->Choose(p).index, 1) << planner->name();
  }
}

TEST(PostPlanner, ParseMethod) {
  EXPECT_EQ(ParseMethod("DE"), Method::kDE);
  EXPECT_THROW(ParseMethod("GO"), std::invalid_argument);
  EXPECT_THROW(ParseMethod("de"), std::invalid_argument);
}

// Random matrices with loose but valid bounds: pruning changes only the work.
class RandomPairs : public ::testing::TestWithParam<int> {};

TEST_P(RandomPairs, PruningIsExact) {
  std::mt19937_64 rng(static_cast<std::uint64_t>(GetParam()));
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int n = 30;
  std::vector<std::vector<JointQuality>> values(n);
  std::vector<std::vector<double>> bounds(n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double r = u(rng);
      JointQuality q = r < 0.2 ? InfeasibleQuality() : r < 0.4 ? Open(-u(rng)) : Ok(u(rng));
      values[i].push_back(q);
      bounds[i].push_back(q.rho + 0.3 * u(rng));
    }
  }
  DenseOracle brute(values), pruned(values);
  pruned.SetPairBounds(bounds);
  SearchOptions off;
  off.prune = false;
  const TupleChoice a = ArgMaxTuple(brute, 2, off);
  const TupleChoice b = ArgMaxTuple(pruned, 2);
  EXPECT_EQ(a.tuple, b.tuple);
  EXPECT_EQ(a.quality.rho, b.quality.rho);
  EXPECT_EQ(a.evaluations, n * n);
  EXPECT_LT(b.evaluations, n * n);
  for (FutureModel model : {FutureModel::kUniform, FutureModel::kGeometric}) {
    ExpectationOptions o;
    o.model = model;
    o.success_probability = 0.3;
    o.search.prune = false;
    const ExpectationChoice ea = ChooseByExpectation(brute, 1, o);
    o.search.prune = true;
    const ExpectationChoice eb = ChooseByExpectation(pruned, 1, o);
    EXPECT_EQ(ea.index, eb.index);
    EXPECT_EQ(ea.expected_quality, eb.expected_quality);
    EXPECT_LE(eb.evaluations, ea.evaluations);
  }
}

INSTANTIATE_TEST_SUITE_P(Seeds, RandomPairs, ::testing::Range(1, 9));

// An additive tuple quality: rho(t) = sum_s v[s][t_s]; exact completion bounds.
class AdditiveOracle : public JointQualityOracle {
 public:
  explicit AdditiveOracle(std::vector<std::vector<double>> v) : v_(std::move(v)) {}
  int SlotSize(int slot) const override { return static_cast<int>(v_.at(slot).size()); }
  JointQuality Evaluate(const Tuple& t) const override {
    ++evaluations;
    return Ok(Sum(t));
  }
  double UpperBound(const Tuple& t) const override { return Sum(t); }
  double UpperBoundOfCompletions(const Tuple& prefix, int total) const override {
    double b = Sum(prefix);
    for (int s = static_cast<int>(prefix.size()); s < total; ++s) {
      b += *std::max_element(v_[s].begin(), v_[s].end());
    }
    return b;
  }
  mutable long evaluations = 0;

 private:
  double Sum(const Tuple& t) const {
    double s = 0.0;
    for (std::size_t k = 0; k < t.size(); ++k) s += v_[k][t[k]];
    return s;
  }
  std::vector<std::vector<double>> v_;
};

TEST(ArgMaxTuple, ThreeSlotsBranchAndBoundEqualsBruteForce) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<std::vector<double>> v(3, std::vector<double>(12));
  for (auto& s : v)
    for (double& x : s) x = u(rng);
  AdditiveOracle q(v);
  const TupleChoice c = ArgMaxTuple(q, 3);
  Tuple expected;
  for (const auto& s : v)
    expected.push_back(static_cast<int>(std::max_element(s.begin(), s.end()) - s.begin()));
  EXPECT_EQ(c.tuple, expected);
  EXPECT_EQ(c.candidates, 12 * 12 * 12);
  EXPECT_LT(c.evaluations, 12 * 12 * 12 / 4);
  SearchOptions off;
  off.prune = false;
  EXPECT_EQ(ArgMaxTuple(q, 3, off).tuple, expected);
}

TEST(ChooseByExpectation, MonteCarloWithTwoLaterAgents) {
  // rho(i, j, k) = a_i + b_j + b_k: every candidate's estimate shares the same
  // sampled b terms (common random numbers), so the arg-max of a is exact.
  const std::vector<double> a{0.1, 0.5, 0.3, 0.45};
  const std::vector<double> b{0.2, 0.0, 0.4, 0.1};
  AdditiveOracle q({a, b, b});
  // Slots 1 and 2 range over b: a stand-in for "my own hypotheses".
  ExpectationOptions o;
  o.model = FutureModel::kUniform;
  o.monte_carlo_samples = 200;
  o.seed = 11;
  const ExpectationChoice c = ChooseByExpectation(q, 2, o);
  EXPECT_EQ(c.index, 1);
  EXPECT_FALSE(c.exact);
  EXPECT_EQ(c.samples, 200);
  // Hoeffding, values in [0, rho_max]: rho_max = 0.5 + 0.4 + 0.4 (exact completion bound).
  EXPECT_NEAR(c.error_bound, 1.3 * std::sqrt(std::log(2.0 / 0.05) / 400.0), 1e-12);
  // E = a_1 + 2 mean(b) = 0.5 + 0.35, up to Monte Carlo error.
  EXPECT_NEAR(c.expected_quality, 0.85, 0.05);
  // Same seed, same answer; DE rollouts run too.
  EXPECT_EQ(ChooseByExpectation(q, 2, o).expected_quality, c.expected_quality);
  o.model = FutureModel::kGeometric;
  o.success_probability = 1.0;  // later agents surely take their best: b = 0.4 each.
  const ExpectationChoice d = ChooseByExpectation(q, 2, o);
  EXPECT_EQ(d.index, 1);
  EXPECT_NEAR(d.expected_quality, 0.5 + 0.8, 1e-12);
}

}  // namespace
}  // namespace cograsp

namespace cograsp {
namespace {

// M slots of N hypotheses with random pairwise collisions: a tuple with an
// incompatible pair is a collision; otherwise rho = sum_s v[s][t_s] when that sum
// reaches the closure threshold, else 0 with signed quality sum - threshold.
class PairwiseOracle : public JointQualityOracle {
 public:
  // @p interchangeable: every slot has the same values and the same clashes
  // (symmetric, and an index clashes with itself), as agents with one set.
  PairwiseOracle(int slots, int n, double infeasible, double threshold, std::uint64_t seed,
                 bool interchangeable = false)
      : slots_(slots), n_(n), threshold_(threshold), interchangeable_(interchangeable) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    v_.assign(static_cast<std::size_t>(slots), std::vector<double>(static_cast<std::size_t>(n)));
    for (auto& s : v_)
      for (double& x : s) x = u(rng);
    if (interchangeable) {
      for (auto& s : v_) s = v_.front();
      clash_.assign(static_cast<std::size_t>(slots * slots * n * n), 0);
      for (int i = 0; i < n; ++i) {
        for (int j = i; j < n; ++j) {
          const bool c = i == j || u(rng) < infeasible;
          for (int a = 0; a < slots; ++a) {
            for (int b = 0; b < slots; ++b) {
              if (a == b) continue;
              clash_[Index(a, i, b, j)] = c;
              clash_[Index(a, j, b, i)] = c;
            }
          }
        }
      }
      return;
    }
    clash_.assign(static_cast<std::size_t>(slots * slots * n * n), 0);
    for (int a = 0; a < slots; ++a) {
      for (int b = a + 1; b < slots; ++b) {
        for (int i = 0; i < n; ++i) {
          for (int j = 0; j < n; ++j) {
            const bool c = u(rng) < infeasible;
            clash_[Index(a, i, b, j)] = c;
            clash_[Index(b, j, a, i)] = c;
          }
        }
      }
    }
  }
  int SlotSize(int slot) const override { return slot < slots_ ? n_ : 0; }
  JointQuality Evaluate(const Tuple& t) const override {
    ++evaluations;
    return Value(t);
  }
  // Halfway between the value and the sum bound: tighter, still an upper bound.
  std::vector<double> TighterUpperBounds(const std::vector<Tuple>& tuples, double) const override {
    std::vector<double> out;
    for (const Tuple& t : tuples) out.push_back(0.5 * (Sum(t) + Value(t).rho));
    return out;
  }
  bool Interchangeable(int a, int b) const override { return a == b || interchangeable_; }
  JointQuality Value(const Tuple& t) const {
    for (std::size_t a = 0; a < t.size(); ++a) {
      for (std::size_t b = a + 1; b < t.size(); ++b) {
        if (clash_[Index(static_cast<int>(a), t[a], static_cast<int>(b), t[b])]) {
          return InfeasibleQuality();
        }
      }
    }
    const double sum = Sum(t);
    if (sum >= threshold_) return Ok(sum);
    return Open(sum - threshold_);
  }
  double UpperBound(const Tuple& t) const override { return Sum(t); }
  double UpperBoundOfCompletions(const Tuple& prefix, int total) const override {
    double b = Sum(prefix);
    for (int s = static_cast<int>(prefix.size()); s < total; ++s) {
      b += *std::max_element(v_[static_cast<std::size_t>(s)].begin(),
                             v_[static_cast<std::size_t>(s)].end());
    }
    return b;
  }
  bool Compatible(int a, int i, int b, int j) const override {
    return a == b || !clash_[Index(a, i, b, j)];
  }
  mutable long evaluations = 0;

 private:
  std::size_t Index(int a, int i, int b, int j) const {
    return static_cast<std::size_t>(((a * slots_ + b) * n_ + i) * n_ + j);
  }
  // Summed in ascending index order when interchangeable, so that permutations
  // have exactly one value.
  double Sum(const Tuple& t) const {
    Tuple order = t;
    if (interchangeable_) std::sort(order.begin(), order.end());
    double s = 0.0;
    for (std::size_t k = 0; k < t.size(); ++k) s += v_[k][static_cast<std::size_t>(order[k])];
    return s;
  }
  int slots_, n_;
  double threshold_;
  bool interchangeable_;
  std::vector<std::vector<double>> v_;
  std::vector<std::uint8_t> clash_;
};

struct TeamCase {
  const char* name;
  int slots, n;
  double infeasible;  // probability that a pair of hypotheses collides.
  double threshold;   // closure threshold of the sum (above the maximum: no closure).
  std::uint64_t seed;
  bool interchangeable = false;  // one set for every slot.
};

class TeamSearch : public ::testing::TestWithParam<TeamCase> {};

TEST_P(TeamSearch, BranchAndBoundEqualsBruteForce) {
  const TeamCase c = GetParam();
  PairwiseOracle brute(c.slots, c.n, c.infeasible, c.threshold, c.seed, c.interchangeable);
  PairwiseOracle pruned(c.slots, c.n, c.infeasible, c.threshold, c.seed, c.interchangeable);
  SearchOptions off;
  off.prune = false;
  SearchOptions small_batches;
  small_batches.batch = 3;
  const TupleChoice a = ArgMaxTuple(brute, c.slots, off);
  for (const SearchOptions& on : {SearchOptions{}, small_batches}) {
    const TupleChoice b = ArgMaxTuple(pruned, c.slots, on);
    EXPECT_EQ(a.tuple, b.tuple) << c.name;
    EXPECT_EQ(a.quality.rho, b.quality.rho) << c.name;
    EXPECT_EQ(a.quality.signed_quality, b.quality.signed_quality) << c.name;
    EXPECT_EQ(a.quality.status, b.quality.status) << c.name;
    EXPECT_EQ(b.candidates, a.candidates) << c.name;
    EXPECT_LE(b.evaluations, a.evaluations) << c.name;
  }
  long total = 1;
  for (int s = 0; s < c.slots; ++s) total *= c.n;
  EXPECT_EQ(a.evaluations, total) << c.name;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, TeamSearch,
    ::testing::Values(TeamCase{"three_free", 3, 12, 0.0, 0.5, 1},
                      TeamCase{"three_half_collide", 3, 12, 0.5, 0.5, 2},
                      TeamCase{"three_mostly_infeasible", 3, 12, 0.85, 0.5, 3},
                      TeamCase{"three_one_feasible_at_most", 3, 10, 0.97, 0.5, 4},
                      TeamCase{"three_all_infeasible", 3, 8, 1.0, 0.5, 5},
                      TeamCase{"three_no_closure", 3, 10, 0.6, 10.0, 6},
                      TeamCase{"four_free", 4, 7, 0.0, 1.0, 7},
                      TeamCase{"four_mostly_infeasible", 4, 8, 0.7, 1.0, 8},
                      TeamCase{"four_nearly_all_infeasible", 4, 8, 0.93, 1.0, 9},
                      TeamCase{"four_all_infeasible", 4, 5, 1.0, 1.0, 10},
                      TeamCase{"four_no_closure", 4, 6, 0.5, 10.0, 11},
                      TeamCase{"four_all_closure", 4, 6, 0.3, 0.0, 12},
                      TeamCase{"two_one_set", 2, 15, 0.3, 0.5, 13, true},
                      TeamCase{"two_one_set_all_infeasible", 2, 6, 1.0, 0.5, 14, true},
                      TeamCase{"three_one_set", 3, 12, 0.3, 0.5, 15, true},
                      TeamCase{"three_one_set_mostly_infeasible", 3, 12, 0.85, 0.5, 16, true},
                      TeamCase{"three_one_set_no_closure", 3, 10, 0.5, 10.0, 17, true},
                      TeamCase{"four_one_set", 4, 8, 0.4, 1.0, 18, true},
                      TeamCase{"four_one_set_nearly_all_infeasible", 4, 9, 0.93, 1.0, 19, true},
                      TeamCase{"four_one_set_all_infeasible", 4, 5, 1.0, 1.0, 20, true}),
    [](const ::testing::TestParamInfo<TeamCase>& info) { return info.param.name; });

}  // namespace
}  // namespace cograsp

namespace cograsp {
namespace {

using testing_de::BruteForceDe;
using testing_de::ReferenceDe;

// PairwiseOracle with looser table bounds (the value's sum plus 0.4 per entry, so
// they separate little, as on the beam) and vertex bounds between the value and
// them that depend on the tuple only: the lazy rankings' vertex-bound step has
// something to do, and its bounds are sometimes loose and sometimes exact.
class LooseOracle : public PairwiseOracle {
 public:
  using PairwiseOracle::PairwiseOracle;
  double UpperBound(const Tuple& t) const override {
    return PairwiseOracle::UpperBound(t) + 0.4 * static_cast<double>(t.size());
  }
  double UpperBoundOfCompletions(const Tuple& prefix, int total) const override {
    return PairwiseOracle::UpperBoundOfCompletions(prefix, total) + 0.4 * total;
  }
  std::vector<double> VertexUpperBounds(const std::vector<Tuple>& tuples) const override {
    std::vector<double> out;
    for (const Tuple& t : tuples) {
      int key = 0;
      for (int i : t) key += i;
      const double gap = UpperBound(t) - Value(t).rho;
      out.push_back(Value(t).rho + gap * static_cast<double>(key % 3) / 4.0);
    }
    return out;
  }
};

struct DeCase {
  const char* name;
  int slots, n;
  double infeasible, threshold;
  std::uint64_t seed;
  bool interchangeable;
  double ps;
  int samples;
};

class DeMonteCarlo : public ::testing::TestWithParam<DeCase> {};

// The fast rollouts (lazy rankings, collision pairs skipped, candidates skipped by
// bound) return the plain computation's choice and estimate to the last bit, with
// and without pruning, and never evaluate more.
TEST_P(DeMonteCarlo, EqualsBruteForceRollouts) {
  const DeCase c = GetParam();
  PairwiseOracle plain(c.slots, c.n, c.infeasible, c.threshold, c.seed, c.interchangeable);
  ExpectationOptions o;
  o.model = FutureModel::kGeometric;
  o.success_probability = c.ps;
  o.monte_carlo_samples = c.samples;
  o.seed = c.seed * 7919 + 3;
  const ReferenceDe want = BruteForceDe(plain, c.slots - 1, o);
  for (bool prune : {true, false}) {
    for (int batch : {64, 1}) {
      for (bool loose : {false, true}) {
        PairwiseOracle tight(c.slots, c.n, c.infeasible, c.threshold, c.seed, c.interchangeable);
        LooseOracle vague(c.slots, c.n, c.infeasible, c.threshold, c.seed, c.interchangeable);
        PairwiseOracle& q = loose ? vague : tight;
        o.search.prune = prune;
        o.search.batch = batch;
        const ExpectationChoice got = ChooseByExpectation(q, c.slots - 1, o);
        EXPECT_EQ(got.index, want.index)
            << c.name << " prune " << prune << " batch " << batch << " loose " << loose;
        EXPECT_EQ(got.expected_quality, want.rho) << c.name << " prune " << prune;
        EXPECT_FALSE(got.exact);
        EXPECT_EQ(got.samples, c.samples);
        EXPECT_LE(q.evaluations, want.evaluations) << c.name;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, DeMonteCarlo,
    ::testing::Values(DeCase{"three_free", 3, 10, 0.0, 0.5, 1, false, 0.5, 64},
                      DeCase{"three_half_collide", 3, 12, 0.5, 0.5, 2, false, 0.5, 64},
                      DeCase{"three_mostly_infeasible", 3, 12, 0.85, 0.5, 3, false, 0.3, 40},
                      DeCase{"three_all_infeasible", 3, 6, 1.0, 0.5, 4, false, 0.5, 16},
                      DeCase{"three_no_closure", 3, 8, 0.4, 10.0, 5, false, 0.5, 32},
                      DeCase{"three_ps_one", 3, 9, 0.3, 0.5, 6, false, 1.0, 8},
                      DeCase{"three_ps_small_ranks_fail", 3, 5, 0.2, 0.5, 7, false, 0.1, 64},
                      DeCase{"three_one_set", 3, 12, 0.3, 0.5, 8, true, 0.5, 64},
                      DeCase{"three_one_set_collide", 3, 14, 0.7, 0.5, 9, true, 0.4, 64},
                      DeCase{"three_one_set_no_closure", 3, 9, 0.3, 10.0, 10, true, 0.5, 24},
                      DeCase{"three_one_set_some_closure", 3, 10, 0.2, 1.4, 11, true, 0.6, 50},
                      DeCase{"four_free", 4, 7, 0.0, 1.0, 12, false, 0.5, 32},
                      DeCase{"four_one_set", 4, 8, 0.4, 1.0, 13, true, 0.5, 32},
                      DeCase{"four_one_set_collide", 4, 9, 0.8, 1.0, 14, true, 0.3, 20},
                      DeCase{"five_one_set", 5, 7, 0.3, 1.5, 15, true, 0.5, 12}),
    [](const ::testing::TestParamInfo<DeCase>& info) { return info.param.name; });

// PairwiseOracle's values rounded up to a coarse grid (bounds too, so they stay
// bounds): many completions tie, and the lower-index rule decides the rankings.
class CoarseOracle : public JointQualityOracle {
 public:
  explicit CoarseOracle(const PairwiseOracle& base) : base_(base) {}
  int SlotSize(int slot) const override { return base_.SlotSize(slot); }
  JointQuality Evaluate(const Tuple& t) const override {
    ++evaluations;
    JointQuality q = base_.Value(t);
    if (q.status == JointStatus::kOk) q.rho = q.signed_quality = Grid(q.rho);
    if (q.status == JointStatus::kNotClosure) q.signed_quality = -1.0;
    return q;
  }
  double UpperBound(const Tuple& t) const override { return Grid(base_.UpperBound(t)); }
  double UpperBoundOfCompletions(const Tuple& p, int total) const override {
    return Grid(base_.UpperBoundOfCompletions(p, total));
  }
  bool Compatible(int a, int i, int b, int j) const override {
    return base_.Compatible(a, i, b, j);
  }
  bool Interchangeable(int a, int b) const override { return base_.Interchangeable(a, b); }
  mutable long evaluations = 0;

 private:
  static double Grid(double v) { return std::ceil(v * 2.0) / 2.0; }
  const PairwiseOracle& base_;
};

TEST(DeMonteCarloTies, LowerIndexDecidesAsInBruteForce) {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const PairwiseOracle base(3, 9, 0.3, 0.8, seed, seed % 2 == 0);
    const CoarseOracle plain(base), q(base);
    ExpectationOptions o;
    o.model = FutureModel::kGeometric;
    o.success_probability = 0.4;
    o.monte_carlo_samples = 48;
    o.seed = seed;
    const ReferenceDe want = BruteForceDe(plain, 2, o);
    const ExpectationChoice got = ChooseByExpectation(q, 2, o);
    EXPECT_EQ(got.index, want.index) << seed;
    EXPECT_EQ(got.expected_quality, want.rho) << seed;
  }
}

// One candidate, two later agents over N hypotheses with seeded values in [0, 1]:
// rho(0, j) = pair[j], rho(0, j, k) = triple[j][k] (k = j collides). The exact DE
// expectation sums P_S(1-P_S)^a P_S(1-P_S)^b over the ranks a, b < N.
class OneCandidateOracle : public JointQualityOracle {
 public:
  OneCandidateOracle(int n, std::uint64_t seed) : n_(n) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int j = 0; j < n; ++j) pair_.push_back(u(rng));
    triple_.assign(static_cast<std::size_t>(n), std::vector<double>(static_cast<std::size_t>(n)));
    for (auto& row : triple_) {
      for (double& v : row) v = u(rng);
    }
  }
  int SlotSize(int slot) const override { return slot == 0 ? 1 : slot < 3 ? n_ : 0; }
  JointQuality Evaluate(const Tuple& t) const override {
    if (t.size() == 2) return Ok(pair_[static_cast<std::size_t>(t[1])]);
    if (t[1] == t[2]) return InfeasibleQuality();
    return Ok(triple_[static_cast<std::size_t>(t[1])][static_cast<std::size_t>(t[2])]);
  }
  double UpperBoundOfCompletions(const Tuple&, int) const override { return 1.0; }
  double Exact(double ps) const {
    auto order = [](const std::vector<double>& v) {
      std::vector<int> idx(v.size());
      for (std::size_t k = 0; k < v.size(); ++k) idx[k] = static_cast<int>(k);
      std::stable_sort(idx.begin(), idx.end(), [&](int a, int b) { return v[a] > v[b]; });
      return idx;
    };
    const std::vector<int> by_pair = order(pair_);
    double e = 0.0;
    for (int a = 0; a < n_; ++a) {
      const int j = by_pair[static_cast<std::size_t>(a)];
      std::vector<double> row = triple_[static_cast<std::size_t>(j)];
      row[static_cast<std::size_t>(j)] = -1.0;  // the collision ranks last (value 0).
      const std::vector<int> by_triple = order(row);
      for (int b = 0; b < n_; ++b) {
        const double v =
            std::max(0.0, row[static_cast<std::size_t>(by_triple[static_cast<std::size_t>(b)])]);
        e += ps * std::pow(1.0 - ps, a) * ps * std::pow(1.0 - ps, b) * v;
      }
    }
    return e;
  }

 private:
  int n_;
  std::vector<double> pair_;
  std::vector<std::vector<double>> triple_;
};

// Hoeffding's claim, checked over independent seeds: with probability >= 1 - delta
// the estimate is within error_bound of the exact expectation. Its spread is far
// inside the bound (Hoeffding assumes the worst spread of a [0, rho_max] value).
TEST(DeMonteCarloError, HoeffdingBoundHoldsOverSeeds) {
  const OneCandidateOracle q(10, 5);
  const double ps = 0.5;
  const double exact = q.Exact(ps);
  ExpectationOptions o;
  o.model = FutureModel::kGeometric;
  o.success_probability = ps;
  o.monte_carlo_samples = 64;
  const int runs = 400;
  int outside = 0;
  double sum = 0.0, sum_sq = 0.0, worst = 0.0, bound = 0.0;
  for (int r = 0; r < runs; ++r) {
    o.seed = 1000 + static_cast<std::uint64_t>(r);
    const ExpectationChoice c = ChooseByExpectation(q, 2, o);
    bound = c.error_bound;
    const double err = c.expected_quality - exact;
    outside += std::abs(err) > c.error_bound;
    worst = std::max(worst, std::abs(err));
    sum += err;
    sum_sq += err * err;
  }
  // rho_max = 1 (the oracle's completion bound), S = 64, delta = 0.05.
  EXPECT_NEAR(bound, std::sqrt(std::log(2.0 / 0.05) / 128.0), 1e-15);
  EXPECT_LE(outside, static_cast<int>(kMonteCarloDelta * runs));
  const double mean = sum / runs;
  const double spread = std::sqrt(sum_sq / runs - mean * mean);
  // Unbiased: the mean error is within 4 standard errors of 0.
  EXPECT_LT(std::abs(mean), 4.0 * spread / std::sqrt(static_cast<double>(runs)));
  EXPECT_LT(worst, bound);
  std::printf(
      "DE Monte Carlo, S = 64, %d seeds: exact %.6f, error spread %.4f, worst %.4f, "
      "Hoeffding bound %.4f, outside %d\n",
      runs, exact, spread, worst, bound, outside);
}

}  // namespace
}  // namespace cograsp
