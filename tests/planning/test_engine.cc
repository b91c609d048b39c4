// The pair engine on real hypotheses (box, Barrett): bounds are upper bounds,
// pruned searches equal brute force, and the observation model's statistics.
#include <cmath>
#include <limits>
#include <memory>

#include <gtest/gtest.h>

#include "cograsp/planning/engine.h"
#include "cograsp/planning/observation.h"
#include "cograsp/planning/preplan_cache.h"
#include "cograsp/planning/preplanner.h"
#include "de_reference.h"

namespace cograsp {
namespace {

// Box + two Barrett hypothesis sets, generated once for the whole suite.
class EngineTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    object_ = std::make_unique<Object>(LoadObject("config/objects/box.yaml"));
    hand_ = std::make_unique<Hand>(LoadHand("config/hands/barrett_bh8_280.yaml"));
    pool_ = std::make_unique<WorkerPool>(2);
    task_ = std::make_unique<GraspMetric>(MakeMetric("T3", DefaultTaskLibraryPath()));
    PreplannerSpec spec;
    spec.kind = "trajectory";
    spec.rings = 3;
    spec.samples_per_ring = 8;
    spec.rolls = 2;
    const auto planner = MakePrePlanner(spec);
    set_a_ = std::make_unique<HypothesisSet>(
        GenerateHypotheses(*planner, *hand_, *object_, *task_, 24, 1, pool_.get()));
    set_b_ = std::make_unique<HypothesisSet>(
        GenerateHypotheses(*planner, *hand_, *object_, *task_, 24, 2, pool_.get()));
    // Epsilon needs a hull per pair (milliseconds): its checks use the top 10.
    small_a_ = std::make_unique<HypothesisSet>(Truncated(*set_a_, 10));
    small_b_ = std::make_unique<HypothesisSet>(Truncated(*set_b_, 10));
  }
  static HypothesisSet Truncated(const HypothesisSet& set, std::size_t n) {
    HypothesisSet t = set;
    t.items.resize(n);
    ComputeEnvelope(&t);
    return t;
  }
  // The (a, b) sets a metric's checks run on.
  static std::vector<const HypothesisSet*> SetsFor(const GraspMetric& metric) {
    if (metric.is_epsilon()) return {small_a_.get(), small_b_.get()};
    return {set_a_.get(), set_b_.get()};
  }
  static void TearDownTestSuite() {
    set_a_.reset();
    set_b_.reset();
    small_a_.reset();
    small_b_.reset();
    task_.reset();
    pool_.reset();
    hand_.reset();
    object_.reset();
  }

  static std::unique_ptr<Object> object_;
  static std::unique_ptr<Hand> hand_;
  static std::unique_ptr<WorkerPool> pool_;
  static std::unique_ptr<GraspMetric> task_;
  static std::unique_ptr<HypothesisSet> set_a_, set_b_, small_a_, small_b_;
};

std::unique_ptr<Object> EngineTest::object_;
std::unique_ptr<Hand> EngineTest::hand_;
std::unique_ptr<WorkerPool> EngineTest::pool_;
std::unique_ptr<GraspMetric> EngineTest::task_;
std::unique_ptr<HypothesisSet> EngineTest::set_a_, EngineTest::set_b_, EngineTest::small_a_,
    EngineTest::small_b_;

TEST_F(EngineTest, HypothesesAreRankedAndScored) {
  ASSERT_EQ(set_a_->items.size(), 24u);
  // Kept in the metric-independent order of SelectHypotheses: epsilon descending.
  for (std::size_t k = 1; k < set_a_->items.size(); ++k) {
    EXPECT_GE(set_a_->items[k - 1].epsilon, set_a_->items[k].epsilon) << k;
  }
  const Hypothesis& best = set_a_->items.front();
  ASSERT_FALSE(best.contacts.empty());
  // The cached single-hand quality is the metric of the cached wrenches.
  EXPECT_DOUBLE_EQ(best.single.rho, task_->Evaluate(best.wrenches).rho);
  EXPECT_EQ(best.wrenches.cols(), static_cast<int>(best.contacts.size()) * 8);
}

TEST_F(EngineTest, SupportBoundsAreUpperBounds) {
  const GraspMetric epsilon;
  for (const GraspMetric* metric : {static_cast<const GraspMetric*>(task_.get()), &epsilon}) {
    TrueHandsOracle q(SetsFor(*metric), *metric, pool_.get());
    std::vector<Tuple> all;
    for (int i = 0; i < q.SlotSize(0); ++i) {
      for (int j = 0; j < q.SlotSize(1); ++j) all.push_back({i, j});
    }
    const auto values = q.EvaluateBatch(all);
    // Target 0: the descent runs its whole budget (the tightest bound it finds).
    const std::vector<double> tighter = q.TighterUpperBounds(all, 0.0);
    std::vector<double> next;
    int closure = 0, tightened = 0;
    for (std::size_t k = 0; k < all.size(); ++k) {
      EXPECT_GE(q.UpperBound(all[k]), values[k].rho - 1e-12) << metric->name();
      EXPECT_GE(tighter[k], values[k].rho) << metric->name() << " " << k;
      EXPECT_LE(tighter[k], q.UpperBound(all[k])) << metric->name();
      tightened += tighter[k] < q.UpperBound(all[k]);
      q.UpperBoundsOfNext({all[k][0]}, &next);
      EXPECT_EQ(next.at(static_cast<std::size_t>(all[k][1])), q.UpperBound(all[k]))
          << metric->name();
      // The completion bound covers the compatible completions (the others collide: rho 0).
      if (values[k].status != JointStatus::kCollision) {
        EXPECT_GE(q.UpperBoundOfCompletions({all[k][0]}, 2), q.UpperBound(all[k]) - 1e-15);
      }
      EXPECT_EQ(q.Compatible(0, all[k][0], 1, all[k][1]),
                values[k].status != JointStatus::kCollision);
      closure += values[k].status == JointStatus::kOk;
    }
    EXPECT_GT(closure, 0) << metric->name();
    EXPECT_GT(tightened, 0) << metric->name();
  }
}

TEST_F(EngineTest, PrunedGoEqualsBruteForce) {
  const GraspMetric epsilon;
  for (const GraspMetric* metric : {static_cast<const GraspMetric*>(task_.get()), &epsilon}) {
    TrueHandsOracle brute(SetsFor(*metric), *metric, pool_.get());
    TrueHandsOracle pruned(SetsFor(*metric), *metric, pool_.get());
    const long n = brute.SlotSize(0) * brute.SlotSize(1);
    SearchOptions off;
    off.prune = false;
    const TupleChoice a = ArgMaxTuple(brute, 2, off);
    const TupleChoice b = ArgMaxTuple(pruned, 2);
    EXPECT_EQ(a.tuple, b.tuple) << metric->name();
    EXPECT_EQ(a.quality.rho, b.quality.rho) << metric->name();
    EXPECT_EQ(brute.evaluated(), n);
    EXPECT_LT(pruned.evaluated(), n) << metric->name();
  }
}

// The referee over DDS loads each agent's hand on its own: a set whose hand is
// a second load of the same model file is interchangeable with the original,
// so a tuple and its swap give one value, bit for bit, on both paths.
TEST_F(EngineTest, ASecondLoadOfTheSameHandIsInterchangeable) {
  const Hand again = LoadHand("config/hands/barrett_bh8_280.yaml");
  ASSERT_NE(&again, hand_.get());
  HypothesisSet copy = *set_a_;
  copy.hand = &again;
  TrueHandsOracle shared({set_a_.get(), set_a_.get()}, *task_, pool_.get());
  TrueHandsOracle loaded_twice({set_a_.get(), &copy}, *task_, pool_.get());
  EXPECT_TRUE(loaded_twice.Interchangeable(0, 1));
  for (const Tuple& t : {Tuple{3, 1}, Tuple{1, 3}, Tuple{7, 2}, Tuple{2, 7}}) {
    const JointQuality a = shared.Evaluate(t), b = loaded_twice.Evaluate(t);
    EXPECT_EQ(a.rho, b.rho) << t[0] << "," << t[1];
    EXPECT_EQ(a.status, b.status) << t[0] << "," << t[1];
  }
  // Another model with the very same hypotheses stays a different hand.
  const Hand jaw = LoadHand("config/hands/parallel_jaw.yaml");
  HypothesisSet foreign = *set_a_;
  foreign.hand = &jaw;
  TrueHandsOracle other_hand({set_a_.get(), &foreign}, *task_, pool_.get());
  EXPECT_FALSE(other_hand.Interchangeable(0, 1));
  TrueHandsOracle other_set({set_a_.get(), set_b_.get()}, *task_, pool_.get());
  EXPECT_FALSE(other_set.Interchangeable(0, 1));
}

// Three and four Barrett hands on the box: most tuples collide. Best-first
// branch and bound with the pairwise collision tables equals brute force.
TEST_F(EngineTest, PrunedTeamGoEqualsBruteForce) {
  const HypothesisSet six_a = Truncated(*set_a_, 6), six_b = Truncated(*set_b_, 6);
  const std::vector<std::vector<const HypothesisSet*>> teams{
      {small_a_.get(), small_b_.get(), small_a_.get()},
      {small_b_.get(), small_a_.get(), small_b_.get()},
      {&six_a, &six_b, &six_a, &six_b}};
  for (const auto& sets : teams) {
    TrueHandsOracle brute(sets, *task_, pool_.get());
    TrueHandsOracle pruned(sets, *task_, pool_.get());
    SearchOptions off;
    off.prune = false;
    const int m = static_cast<int>(sets.size());
    const TupleChoice a = ArgMaxTuple(brute, m, off);
    const TupleChoice b = ArgMaxTuple(pruned, m);
    EXPECT_GE(pruned.TighterUpperBounds({a.tuple}, 0.0).front(), a.quality.rho) << m;
    EXPECT_GE(pruned.TighterUpperBounds({a.tuple}, a.quality.rho).front(), a.quality.rho) << m;
    EXPECT_GE(pruned.UpperBound(a.tuple), a.quality.rho) << m;
    EXPECT_GE(pruned.UpperBoundOfCompletions({a.tuple[0]}, m), a.quality.rho) << m;
    EXPECT_GE(pruned.UpperBoundOfCompletions({a.tuple[0], a.tuple[1]}, m), a.quality.rho) << m;
    EXPECT_EQ(a.tuple, b.tuple) << m;
    EXPECT_EQ(a.quality.rho, b.quality.rho) << m;
    EXPECT_EQ(a.quality.status, b.quality.status) << m;
    // Brute force visits every tuple; the oracle computes one value per class of
    // tuples equal up to a permutation of interchangeable slots (same set).
    EXPECT_EQ(a.evaluations, a.candidates) << m;
    EXPECT_TRUE(brute.Interchangeable(0, 2)) << m;
    EXPECT_FALSE(brute.Interchangeable(0, 1)) << m;
    long ascending = 0;
    Tuple t(static_cast<std::size_t>(m), 0);
    for (long k = 0; k < a.candidates; ++k) {
      long rest = k;
      for (int s = m - 1; s >= 0; --s) {
        t[static_cast<std::size_t>(s)] = static_cast<int>(rest % brute.SlotSize(s));
        rest /= brute.SlotSize(s);
      }
      bool canonical = true;
      for (int s = 0; s < m; ++s) {
        for (int u = s + 1; u < m; ++u) {
          if (brute.Interchangeable(s, u) &&
              t[static_cast<std::size_t>(s)] > t[static_cast<std::size_t>(u)]) {
            canonical = false;
          }
        }
      }
      ascending += canonical;
    }
    EXPECT_EQ(brute.evaluated(), ascending) << m;
    Tuple swapped = a.tuple;
    std::swap(swapped[0], swapped[2]);
    EXPECT_EQ(brute.Evaluate(swapped).rho, a.quality.rho) << m;
    EXPECT_LT(pruned.evaluated(), brute.evaluated()) << m;
  }
}

TEST_F(EngineTest, OwnHandOracleIsSymmetricAndRejectsRepeats) {
  OwnHandOracle q(set_a_.get(), {}, *task_, pool_.get());
  EXPECT_EQ(q.Evaluate({0, 0}).status, JointStatus::kCollision);
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) EXPECT_EQ(q.Evaluate({i, j}).rho, q.Evaluate({j, i}).rho);
  }
  // One slot, no context: the single-hand quality.
  EXPECT_DOUBLE_EQ(q.Evaluate({3}).rho, set_a_->items[3].single.rho);
}

TEST_F(EngineTest, PrunedExpectationsEqualBruteForce) {
  for (FutureModel model : {FutureModel::kUniform, FutureModel::kGeometric}) {
    OwnHandOracle brute(set_a_.get(), {}, *task_, pool_.get());
    OwnHandOracle pruned(set_a_.get(), {}, *task_, pool_.get());
    ExpectationOptions o;
    o.model = model;
    o.success_probability = 0.5;
    o.search.prune = false;
    const ExpectationChoice a = ChooseByExpectation(brute, 1, o);
    o.search.prune = true;
    const ExpectationChoice b = ChooseByExpectation(pruned, 1, o);
    EXPECT_EQ(a.index, b.index);
    EXPECT_DOUBLE_EQ(a.expected_quality, b.expected_quality);
    EXPECT_LE(pruned.evaluated(), brute.evaluated());
  }
}

TEST_F(EngineTest, OwnHandCompatibleIsThePairCollision) {
  OwnHandOracle q(set_a_.get(), {}, *task_, pool_.get());
  const int n = static_cast<int>(set_a_->items.size());
  int incompatible = 0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const bool fits = q.Compatible(0, i, 1, j);
      EXPECT_EQ(fits, q.Evaluate({i, j}).status != JointStatus::kCollision) << i << " " << j;
      EXPECT_EQ(fits, q.Compatible(2, j, 1, i));
      incompatible += !fits;
    }
  }
  EXPECT_GT(incompatible, n);             // more than the repeats: some poses collide.
  EXPECT_TRUE(q.Compatible(1, 3, 1, 3));  // one slot: no pair.
}

// DE with two and three later agents on real hypotheses (box, T3, 24 Barrett
// grasps): the choices and estimates of the rollouts evaluated in full, one
// rollout after another (the implementation before the lazy rankings), printed
// with 17 digits.
TEST_F(EngineTest, MonteCarloDeMatchesFullRollouts) {
  struct Case {
    int later;
    double ps;
    std::uint64_t seed;
    int index;
    double estimate;
  };
  const Case cases[] = {{2, 0.5, 1, 7, 0.77650840587025105},
                        {2, 0.3, 7, 7, 0.62104025605263491},
                        {2, 0.8, 11, 7, 0.78750577633871666},
                        {3, 0.5, 3, 18, 0.54392832940214841}};
  for (const Case& c : cases) {
    OwnHandOracle q(set_a_.get(), {}, *task_, pool_.get());
    ExpectationOptions o;
    o.model = FutureModel::kGeometric;
    o.success_probability = c.ps;
    o.monte_carlo_samples = 32;
    o.seed = c.seed;
    const ExpectationChoice got = ChooseByExpectation(q, c.later, o);
    EXPECT_EQ(got.index, c.index) << c.later << " " << c.seed;
    // The estimate is a mean of rho values; rho's LPs round in the last bits (1e-13
    // relative between simplex versions), so it is compared to 1e-12 relative.
    EXPECT_NEAR(got.expected_quality, c.estimate, 1e-12 * c.estimate) << c.later << " " << c.seed;
  }
}

// Agent 1's DE decision with two and three later agents on real hypotheses (box,
// T3, whose vertex bounds the lazy rankings use): the same choice and estimate, to
// the last bit, as the plain computation (every completion of every rollout's
// prefix evaluated and sorted), on a pool of one thread and of two; and the same
// evaluations and vertex bounds on both pools (the search does not depend on timing).
TEST_F(EngineTest, DeDecisionEqualsPlainRolloutsOnOneAndTwoThreads) {
  struct Case {
    int agents;
    std::size_t n;
    double ps;
    int samples;
    std::uint64_t seed;
  };
  const Case cases[] = {{3, 24, 0.5, 32, 1},
                        {3, 16, 0.3, 24, 5},
                        {3, 20, 0.8, 16, 8},
                        {4, 12, 0.5, 16, 3},
                        {4, 10, 0.7, 12, 9}};
  WorkerPool one(1);
  for (const Case& c : cases) {
    const HypothesisSet set = Truncated(*set_a_, c.n);
    ExpectationOptions o;
    o.model = FutureModel::kGeometric;
    o.success_probability = c.ps;
    o.monte_carlo_samples = c.samples;
    o.seed = c.seed;
    OwnHandOracle plain(&set, {}, *task_, pool_.get());
    const testing_de::ReferenceDe want = testing_de::BruteForceDe(plain, c.agents - 1, o);
    long evaluated[2] = {0, 0}, bounded[2] = {0, 0};
    for (WorkerPool* pool : {&one, pool_.get()}) {
      const int p = pool == &one ? 0 : 1;
      OwnHandOracle q(&set, {}, *task_, pool);
      const ExpectationChoice got = ChooseByExpectation(q, c.agents - 1, o);
      EXPECT_EQ(got.index, want.index) << c.agents << " agents, seed " << c.seed << ", pool " << p;
      EXPECT_EQ(got.expected_quality, want.rho) << c.agents << " agents, seed " << c.seed;
      EXPECT_LT(q.evaluated(), plain.evaluated()) << c.agents << " agents, seed " << c.seed;
      evaluated[p] = q.evaluated();
      bounded[p] = q.vertex_bounded();
    }
    EXPECT_EQ(evaluated[0], evaluated[1]) << c.agents << " agents, seed " << c.seed;
    EXPECT_EQ(bounded[0], bounded[1]) << c.agents << " agents, seed " << c.seed;
    EXPECT_GT(bounded[0], 0) << c.agents << " agents, seed " << c.seed;
  }
}

TEST_F(EngineTest, VertexBoundsAreUpperBounds) {
  OwnHandOracle q(set_a_.get(), {}, *task_, pool_.get());
  std::vector<Tuple> tuples;
  for (int i = 0; i < 12; ++i) {
    for (int j = i + 1; j < 12; ++j) tuples.push_back({i, j});
  }
  const std::vector<double> bounds = q.VertexUpperBounds(tuples);
  int tight = 0;
  for (std::size_t k = 0; k < tuples.size(); ++k) {
    const double rho = q.Evaluate(tuples[k]).rho;
    EXPECT_GE(bounds[k], rho) << tuples[k][0] << " " << tuples[k][1];
    EXPECT_LE(bounds[k], q.UpperBound(tuples[k])) << tuples[k][0] << " " << tuples[k][1];
    tight += rho > 0.0 && bounds[k] <= rho * (1.0 + 2.0 * GraspMetric::kRefinedSlack);
  }
  // T3's load vertices (e_fy +- e_tau_z) decide rho for most of these pairs.
  EXPECT_GT(tight, static_cast<int>(tuples.size()) / 2);
  // A key bounded once is not bounded again; an evaluated key gives its value.
  const long bounded = q.vertex_bounded();
  EXPECT_EQ(q.VertexUpperBounds({{1, 0}}).front(), q.Evaluate({0, 1}).rho);
  EXPECT_EQ(q.vertex_bounded(), bounded);
  EXPECT_EQ(GraspMetric().VertexUpperBound(set_a_->items[0].wrenches),
            std::numeric_limits<double>::infinity());
}

// Triples bounded after the pairs they contain start their LPs from the pairs' optimal bases
// (and pairs from their single hypotheses'): the same bounds as solved cold, to round-off.
TEST_F(EngineTest, VertexBoundsStartedFromSubTuplesEqualTheColdOnes) {
  const int n = 10;
  std::vector<Tuple> pairs, triples;
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      pairs.push_back({j, i});
      for (int k = j + 1; k < n; ++k) triples.push_back({k, i, j});
    }
  }
  OwnHandOracle cold(set_a_.get(), {}, *task_, pool_.get());
  OwnHandOracle started(set_a_.get(), {}, *task_, pool_.get());
  const std::vector<double> want = cold.VertexUpperBounds(triples);
  started.VertexUpperBounds(pairs);
  const std::vector<double> got = started.VertexUpperBounds(triples);
  EXPECT_EQ(started.vertex_bounded(), static_cast<long>(pairs.size() + triples.size()));
  int tight = 0, feasible = 0;
  for (std::size_t k = 0; k < triples.size(); ++k) {
    const std::string what = std::to_string(triples[k][0]) + " " + std::to_string(triples[k][1]) +
                             " " + std::to_string(triples[k][2]);
    EXPECT_LE(std::abs(got[k] - want[k]), 1e-9 * want[k]) << what;
    const JointQuality value = cold.Evaluate(triples[k]);
    EXPECT_GE(got[k], value.rho) << what;
    EXPECT_LE(got[k], started.UpperBound(triples[k])) << what;
    if (value.status == JointStatus::kCollision) continue;
    ++feasible;
    tight += value.rho > 0.0 && got[k] <= value.rho * (1.0 + 2.0 * GraspMetric::kRefinedSlack);
  }
  EXPECT_GT(tight, feasible / 2);
}

// OwnHandOracle's one-pass table bounds of a ranking equal UpperBound of each completion
// (with and without context), and its evaluations' collisions (from Compatible's cache)
// are HypothesesCollide's, checked here directly.
TEST_F(EngineTest, OwnHandBoundsOfNextAndCollisionsEqualThePlainOnes) {
  const int n = static_cast<int>(set_a_->items.size());
  OwnHandOracle plain(set_a_.get(), {}, *task_, nullptr);
  OwnHandOracle context(set_a_.get(), {&set_a_->items[5]}, *task_, nullptr);
  int collisions = 0;
  for (const OwnHandOracle* q : {&plain, &context}) {
    for (const Tuple& prefix : {Tuple{}, Tuple{3}, Tuple{7, 1}}) {
      std::vector<double> next;
      q->UpperBoundsOfNext(prefix, &next);
      ASSERT_EQ(next.size(), static_cast<std::size_t>(n));
      for (int j = 0; j < n; ++j) {
        Tuple t = prefix;
        t.push_back(j);
        EXPECT_EQ(next[static_cast<std::size_t>(j)], q->UpperBound(t)) << j;
      }
    }
  }
  const Hand& hand = *set_a_->hand;
  for (int i = 0; i < 8; ++i) {
    for (int j = 0; j < 8; ++j) {
      const bool fits = plain.Compatible(0, i, 1, j);  // fills the cache first
      const JointQuality got = plain.Evaluate({i, j});
      const Hypothesis& a = set_a_->items[static_cast<std::size_t>(std::min(i, j))];
      const Hypothesis& b = set_a_->items[static_cast<std::size_t>(std::max(i, j))];
      const bool collide = i == j || HypothesesCollide(hand, a, hand, b);
      EXPECT_EQ(got.status == JointStatus::kCollision, collide) << i << " " << j;
      EXPECT_EQ(fits, !collide) << i << " " << j;
      if (!collide) {
        WrenchMatrix w(6, a.wrenches.cols() + b.wrenches.cols());
        w << a.wrenches, b.wrenches;
        EXPECT_EQ(got.rho, task_->Evaluate(w).rho) << i << " " << j;
      }
      collisions += collide;
    }
  }
  EXPECT_GE(collisions, 8);  // at least the 8 repeats (i == j)
}

TEST_F(EngineTest, ContextJoinsEveryEvaluation) {
  // With hypothesis 0 as observed context, a 1-tuple {j} is the pair (0, j).
  OwnHandOracle pair(set_a_.get(), {}, *task_, nullptr);
  OwnHandOracle with_context(set_a_.get(), {&set_a_->items[0]}, *task_, nullptr);
  for (int j = 1; j < 8; ++j) {
    EXPECT_EQ(with_context.Evaluate({j}).rho, pair.Evaluate({0, j}).rho) << j;
  }
}

// Issue 16.2: observation noise can make two observed grasps, re-created with the
// observer's hand, overlap each other. That overlap must not make every option a
// collision (all tied, lowest index wins): the last agent still takes the best
// option that is collision-free with each observed grasp.
TEST_F(EngineTest, OverlappingObservationsDoNotMakeEveryOptionCollide) {
  for (std::size_t observed : {0u, 3u, 7u}) {
    // Two observations at one pose: they collide with each other.
    const Hypothesis first = set_a_->items[observed], second = set_a_->items[observed];
    ASSERT_TRUE(HypothesesCollide(*hand_, first, *hand_, second));
    OwnHandOracle overlapping(set_a_.get(), {&first, &second}, *task_, pool_.get());
    OwnHandOracle single(set_a_.get(), {&first}, *task_, pool_.get());
    const TupleChoice got = ArgMaxTuple(overlapping, 1);
    const TupleChoice want = ArgMaxTuple(single, 1);
    EXPECT_NE(got.quality.status, JointStatus::kCollision) << observed;
    EXPECT_EQ(got.tuple, want.tuple) << observed;
    EXPECT_EQ(got.quality.rho, want.quality.rho) << observed;
    EXPECT_FALSE(HypothesesCollide(*hand_, first, *hand_, set_a_->items[got.tuple[0]]));
  }
}

TEST_F(EngineTest, PreplanCacheGivesTheSameHypotheses) {
  PreplannerSpec spec;
  spec.kind = "primitive";
  spec.density = 0.5;  // the cache is the point here, not the grid: 112 approaches.
  const auto planner = MakePrePlanner(spec);
  PreplanCache cache;
  const HypothesisSet direct =
      GenerateHypotheses(*planner, *hand_, *object_, *task_, 10, 1, pool_.get());
  const HypothesisSet first =
      GenerateHypotheses(*planner, *hand_, *object_, *task_, 10, 1, pool_.get(), {}, &cache);
  // A different seed: the primitive sampler does not use it, so the entry is shared.
  const HypothesisSet second =
      GenerateHypotheses(*planner, *hand_, *object_, *task_, 10, 9, pool_.get(), {}, &cache);
  EXPECT_EQ(cache.size(), 1u);
  ASSERT_EQ(direct.items.size(), first.items.size());
  for (std::size_t k = 0; k < direct.items.size(); ++k) {
    EXPECT_EQ(direct.items[k].pose, first.items[k].pose);
    EXPECT_EQ(direct.items[k].wrenches, second.items[k].wrenches);
    EXPECT_EQ(direct.items[k].single.rho, second.items[k].single.rho);
  }
}

TEST(Observation, ZeroNoiseIsTheTruth) {
  ObservationSpec none;
  none.sigma_position = 0.0;
  none.sigma_rotation_deg = 0.0;
  std::mt19937_64 rng(3);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(0.1, -0.2, 0.3);
  const Eigen::Isometry3d seen = SampleObservedPose(X, none, &rng);
  EXPECT_TRUE(seen.isApprox(X, 1e-14));
}

TEST(Observation, NoiseHasTheStatedSpread) {
  ObservationSpec noise;
  noise.sigma_position = 0.005;
  noise.sigma_rotation_deg = 2.0;
  std::mt19937_64 rng = ObservationStream(42, 0, 1);
  const int n = 20000;
  double sum = 0, sum2 = 0, abs_angle = 0;
  for (int k = 0; k < n; ++k) {
    const Eigen::Isometry3d seen = SampleObservedPose(Eigen::Isometry3d::Identity(), noise, &rng);
    const double x = seen.translation().x();
    sum += x;
    sum2 += x * x;
    abs_angle += Eigen::AngleAxisd(seen.rotation()).angle();
  }
  EXPECT_NEAR(sum / n, 0.0, 4 * 0.005 / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.005, 0.005 * 0.03);
  // |N(0, s)| has mean s sqrt(2 / pi).
  const double s = 2.0 * M_PI / 180.0;
  EXPECT_NEAR(abs_angle / n, s * std::sqrt(2.0 / M_PI), s * 0.03);
}

// The position noise is three N(0, sigma^2) draws, z first, then y, then x,
// whichever compiler built the program (a draw order left to the compiler gave
// GCC and clang builds other observations, hence other choices, from one seed).
TEST(Observation, DrawOrderIsFixedWhateverTheCompiler) {
  ObservationSpec noise;
  noise.sigma_position = 0.5;
  noise.sigma_rotation_deg = 0.0;
  std::mt19937_64 rng(7), reference(7);
  std::normal_distribution<double> n(0.0, 1.0);
  const double first = n(reference);
  const double second = n(reference);
  const double third = n(reference);
  const Eigen::Isometry3d seen = SampleObservedPose(Eigen::Isometry3d::Identity(), noise, &rng);
  EXPECT_EQ(seen.translation(), Eigen::Vector3d(0.5 * third, 0.5 * second, 0.5 * first));
  EXPECT_NE(first, third);
}

TEST(Observation, StreamsDependOnObservedAndRecipient) {
  EXPECT_EQ(ObservationStream(1, 0, 1)(), ObservationStream(1, 0, 1)());
  EXPECT_NE(ObservationStream(1, 0, 1)(), ObservationStream(1, 0, 2)());
  EXPECT_NE(ObservationStream(1, 0, 2)(), ObservationStream(1, 1, 2)());
}

}  // namespace
}  // namespace cograsp
