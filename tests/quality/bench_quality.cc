/// @file Speed of the grasp-quality library on wrench sets of two-hand size
/// (6, 10, 14 contacts x 8 edges): epsilon, rho for one task and for all six tasks,
/// rho cold against warm-started (QDistanceSolver) for the tasks of one grasp and for a row of
/// pairs sharing one hand, Clp cold and warm on the same LPs,
/// d+ (non-closure), and the full qhull hull under GraspIt!'s options as the baseline.
/// Run: bench_quality --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <ClpSimplex.hpp>

#include "cograsp/quality/quality.h"
#include "cograsp/quality/report.h"
#include "hull.h"
#include "quality_test_util.h"

namespace cograsp {
namespace {

// Contacts on a sphere of radius 0.1 (inward normals tilted), mu 0.5, 8 edges; the first
// force-closure set drawn from a fixed seed.
WrenchMatrix SphereGrasp(int num_contacts) {
  std::mt19937_64 rng(1000 + num_contacts);
  std::normal_distribution<double> gauss(0.0, 1.0);
  WrenchFrame frame;
  frame.max_radius = 0.1;
  while (true) {
    std::vector<Contact> contacts;
    for (int i = 0; i < num_contacts; ++i) {
      Eigen::Vector3d p(gauss(rng), gauss(rng), gauss(rng));
      p = 0.1 * p.normalized();
      Eigen::Vector3d tilt(gauss(rng), gauss(rng), gauss(rng));
      Contact c;
      c.position = p;
      c.normal = (-p.normalized() + 0.15 * tilt).normalized();
      c.friction = 0.5;
      contacts.push_back(c);
    }
    const WrenchMatrix w = PrimitiveWrenches(contacts, frame);
    if (ComputeEpsilon(w).force_closure) return w;
  }
}

// Two hands on a 0.25 x 0.1 x 0.1 box: contacts in pairs on the +-y faces (as finger pads
// give), spread along x: a structured set with many coplanar wrenches.
WrenchMatrix BoxGrasp(int num_contacts) {
  WrenchFrame frame;
  frame.max_radius = 0.1436;
  return PrimitiveWrenches(test::BoxPairContacts(num_contacts), frame);
}

const TaskLibrary& Tasks() {
  static const TaskLibrary tasks =
      LoadTaskLibrary(std::string(COGRASP_SOURCE_DIR) + "/config/tasks.yaml");
  return tasks;
}

WrenchMatrix SetFor(const benchmark::State& state) {
  const int contacts = static_cast<int>(state.range(0));
  return state.range(1) == 0 ? SphereGrasp(contacts) : BoxGrasp(contacts);
}

void BM_Epsilon(benchmark::State& state) {
  const WrenchMatrix w = SetFor(state);
  for (auto _ : state) benchmark::DoNotOptimize(ComputeEpsilon(w));
}

// Epsilon from the full hull (qhull default merging, joggle on error): the reference route.
void BM_EpsilonFullHull(benchmark::State& state) {
  const WrenchMatrix w = SetFor(state);
  for (auto _ : state) benchmark::DoNotOptimize(internal::EpsilonByFullHull(w));
}

// The qhull active set alone (the fallback of ComputeEpsilon).
void BM_EpsilonActiveSet(benchmark::State& state) {
  const WrenchMatrix w = SetFor(state);
  for (auto _ : state) benchmark::DoNotOptimize(internal::EpsilonByActiveSet(w));
}

// The expanding polytope alone, with its size: support-set vertices, points added, facets
// made and left, and whether it certified its answer (1) or would fall back (0).
void BM_EpsilonExpanding(benchmark::State& state) {
  const WrenchMatrix w = SetFor(state);
  internal::ExpandingPolytopeStats stats;
  bool certified = false;
  for (auto _ : state) {
    EpsilonResult result;
    certified = internal::EpsilonByExpandingPolytope(w, &result, &stats);
    benchmark::DoNotOptimize(result);
  }
  state.counters["certified"] = certified;
  state.counters["vertices"] = static_cast<double>(stats.support_set.size());
  state.counters["facets_made"] = stats.facets_created;
  state.counters["facets_left"] = stats.live_facets;
  state.counters["orthogonalised"] = stats.normals_orthogonalised;
}

// What an incremental qhull (qh_addpoint) would at least have to build: one qhull hull of
// the expanding polytope's final support set.
void BM_QhullOfSupportSet(benchmark::State& state) {
  const WrenchMatrix w = SetFor(state);
  internal::ExpandingPolytopeStats stats;
  EpsilonResult result;
  internal::EpsilonByExpandingPolytope(w, &result, &stats);
  WrenchMatrix subset(6, static_cast<Eigen::Index>(stats.support_set.size()));
  for (std::size_t k = 0; k < stats.support_set.size(); ++k) {
    subset.col(k) = w.col(stats.support_set[k]);
  }
  internal::HullRun run;
  for (auto _ : state) benchmark::DoNotOptimize(run = internal::RunQhull(subset, "", nullptr));
  state.counters["ok"] = run.ok;
  state.counters["vertices"] = static_cast<double>(subset.cols());
}

// ComputeEpsilon over 200 random force-closure-or-not grasps per size (sphere contacts,
// mu 0.3-0.8, seeds fixed): the time per set, and how many of the 200 fell back to qhull.
void BM_EpsilonRandomSets(benchmark::State& state) {
  const int contacts = static_cast<int>(state.range(0));
  std::vector<WrenchMatrix> sets;
  std::mt19937_64 rng(5000 + contacts);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> mu(0.3, 0.8);
  WrenchFrame frame;
  frame.max_radius = 0.1;
  for (int s = 0; s < 200; ++s) {
    std::vector<Contact> cs;
    for (int i = 0; i < contacts; ++i) {
      Eigen::Vector3d p(gauss(rng), gauss(rng), gauss(rng));
      p = 0.1 * p.normalized();
      Eigen::Vector3d tilt(gauss(rng), gauss(rng), gauss(rng));
      Contact c;
      c.position = p;
      c.normal = (-p.normalized() + 0.15 * tilt).normalized();
      c.friction = mu(rng);
      cs.push_back(c);
    }
    sets.push_back(PrimitiveWrenches(cs, frame));
  }
  int fallbacks = 0;
  int closures = 0;
  for (const WrenchMatrix& w : sets) {
    EpsilonResult result;
    if (!internal::EpsilonByExpandingPolytope(w, &result)) ++fallbacks;
    closures += result.force_closure;
  }
  for (auto _ : state) {
    for (const WrenchMatrix& w : sets) benchmark::DoNotOptimize(ComputeEpsilon(w));
  }
  state.counters["fallbacks_of_200"] = fallbacks;
  state.counters["closures_of_200"] = closures;
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(sets.size()));
}

void BM_RhoOneTask(benchmark::State& state) {
  const WrenchMatrix w = SetFor(state);
  const Task& task = Tasks()[3];  // T4: 16 vertices, the largest standard task
  for (auto _ : state) benchmark::DoNotOptimize(TaskRhoLp(w, task));
}

// All six tasks in one call: the 12 shared background vertices are solved once.
void BM_RhoAllTasks(benchmark::State& state) {
  const WrenchMatrix w = SetFor(state);
  for (auto _ : state) benchmark::DoNotOptimize(TaskRhoLp(w, Tasks()));
}

// All six tasks, one call per task.
void BM_RhoAllTasksSeparately(benchmark::State& state) {
  const WrenchMatrix w = SetFor(state);
  for (auto _ : state) {
    for (const Task& task : Tasks()) benchmark::DoNotOptimize(TaskRhoLp(w, task));
  }
}

// The tasks of one grasp, one call per task, through one QDistanceSolver: the first task
// starts cold (Reset), the later ones reuse the basis and the shared background gauges.
void BM_RhoAllTasksSeparatelyWarm(benchmark::State& state) {
  const WrenchMatrix w = SetFor(state);
  QDistanceSolver solver;
  for (auto _ : state) {
    solver.Reset();
    for (const Task& task : Tasks()) benchmark::DoNotOptimize(solver.Rho(w, task));
  }
}

// A row of pairs that share one hand: hand 1 fixed (7 sphere contacts, mu 0.3-0.8), hand 2
// one of kRowLength other such grasps; W = [hand 1 | hand 2], 112 wrenches (the counter
// `closures` says how many pairs are force closure).
constexpr int kRowLength = 20;

std::vector<WrenchMatrix> PairRow() {
  std::mt19937_64 rng(7000);
  WrenchFrame frame;
  frame.max_radius = 0.1;
  auto hand = [&]() { return PrimitiveWrenches(test::RandomSphereContacts(7, &rng), frame); };
  const WrenchMatrix shared = hand();
  std::vector<WrenchMatrix> row;
  for (int k = 0; k < kRowLength; ++k) row.push_back(UniteWrenches(shared, hand()));
  return row;
}

// Seconds per pair (the row is one iteration).
void PerPair(benchmark::State& state, const std::vector<WrenchMatrix>& row) {
  state.counters["per_pair"] = benchmark::Counter(
      static_cast<double>(row.size()),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// gauge(q) = min{1^T lambda : W lambda = q, lambda >= 0} by Clp, one ClpSimplex kept
// between LPs: only the row bounds change between vertices (Clp's dual simplex goes on from
// its basis), and between pairs only hand 2's coefficients (the basis is kept, the
// factorisation redone). Cold: a new ClpSimplex per LP.
class ClpGauge {
 public:
  explicit ClpGauge(const WrenchMatrix& w) {
    const int n = static_cast<int>(w.cols());
    std::vector<int> starts(n + 1);
    std::vector<int> rows;
    std::vector<double> values;
    for (int j = 0; j < n; ++j) {
      starts[j] = static_cast<int>(rows.size());
      for (int i = 0; i < 6; ++i) {
        rows.push_back(i);
        values.push_back(w(i, j));
      }
    }
    starts[n] = static_cast<int>(rows.size());
    const std::vector<double> lower(n, 0.0), upper(n, COIN_DBL_MAX), cost(n, 1.0);
    const std::vector<double> zero(6, 0.0);
    model_.setLogLevel(0);
    model_.scaling(0);
    model_.loadProblem(n, 6, starts.data(), rows.data(), values.data(), lower.data(), upper.data(),
                       cost.data(), zero.data(), zero.data());
  }

  // Replaces columns first..end of W (the other hand), keeping the basis.
  void ReplaceColumns(const WrenchMatrix& w, int first) {
    for (int j = first; j < static_cast<int>(w.cols()); ++j) {
      for (int i = 0; i < 6; ++i) model_.modifyCoefficient(i, j, w(i, j), true);
    }
    model_.setWhatsChanged(0);
  }

  // The gauge, or +inf when q is outside the cone of W.
  double Gauge(const Eigen::Matrix<double, 6, 1>& q) {
    for (int i = 0; i < 6; ++i) model_.setRowBounds(i, q(i), q(i));
    model_.dual();
    if (model_.isProvenOptimal()) return model_.objectiveValue();
    if (model_.isProvenPrimalInfeasible()) return std::numeric_limits<double>::infinity();
    model_.primal();
    return model_.isProvenOptimal() ? model_.objectiveValue()
                                    : std::numeric_limits<double>::infinity();
  }

 private:
  ClpSimplex model_;
};

double ClpRhoFromGauges(ClpGauge* clp, const Task& task) {
  double max_gauge = 0.0;
  for (Eigen::Index k = 0; k < task.vertices.cols(); ++k) {
    if (task.vertices.col(k).isZero(0.0)) continue;
    max_gauge = std::max(max_gauge, clp->Gauge(task.vertices.col(k)));
  }
  return std::isfinite(max_gauge) && max_gauge > 0.0 ? 1.0 / max_gauge : 0.0;
}

// Row of pairs, task T4, cold: TaskRhoLp per pair.
void BM_RhoPairRowCold(benchmark::State& state) {
  const std::vector<WrenchMatrix> row = PairRow();
  const Task& task = Tasks()[3];
  int closures = 0;
  for (auto _ : state) {
    closures = 0;
    for (const WrenchMatrix& w : row) closures += TaskRhoLp(w, task) > 0.0;
  }
  PerPair(state, row);
  state.counters["closures"] = closures;
}

// Row of pairs, task T4, one QDistanceSolver along the row (the basis of the previous
// pair's first LP is suggested to the next pair).
void BM_RhoPairRowWarm(benchmark::State& state) {
  const std::vector<WrenchMatrix> row = PairRow();
  const Task& task = Tasks()[3];
  QDistanceSolver solver;
  double max_difference = 0.0;
  for (const WrenchMatrix& w : row) {
    max_difference = std::max(max_difference, std::abs(solver.Rho(w, task) - TaskRhoLp(w, task)));
  }
  solver.Reset();
  for (auto _ : state) {
    for (const WrenchMatrix& w : row) benchmark::DoNotOptimize(solver.Rho(w, task));
  }
  PerPair(state, row);
  state.counters["max_diff_vs_cold"] = max_difference;
  const QDistanceSolver::Stats stats = solver.stats();
  state.counters["pivots_per_lp"] = static_cast<double>(stats.pivots) / std::max(1L, stats.lps);
  state.counters["accepted_of_suggested"] =
      static_cast<double>(stats.accepted_bases) / std::max(1L, stats.suggested_bases);
}

// Row of pairs, task T4, RhoPair: the shared hand's bases offered to every pair. Hand 1 is
// solved alone once (the first pass, outside the timing loop, as a planner evaluating many
// rows of one hand would); the counter says how many LPs started from a hand basis.
std::vector<WrenchMatrix> PairRowOthers(WrenchMatrix* shared) {
  std::mt19937_64 rng(7000);
  WrenchFrame frame;
  frame.max_radius = 0.1;
  auto hand = [&]() { return PrimitiveWrenches(test::RandomSphereContacts(7, &rng), frame); };
  *shared = hand();
  std::vector<WrenchMatrix> others;
  for (int k = 0; k < kRowLength; ++k) others.push_back(hand());
  return others;
}

void BM_RhoPairRowShared(benchmark::State& state) {
  WrenchMatrix shared;
  const std::vector<WrenchMatrix> others = PairRowOthers(&shared);
  const Task& task = Tasks()[3];
  QDistanceSolver solver;
  double max_difference = 0.0;
  for (const WrenchMatrix& other : others) {
    max_difference =
        std::max(max_difference, std::abs(solver.RhoPair(shared, other, task) -
                                          TaskRhoLp(UniteWrenches(shared, other), task)));
  }
  const QDistanceSolver::Stats before = solver.stats();
  for (auto _ : state) {
    for (const WrenchMatrix& other : others) {
      benchmark::DoNotOptimize(solver.RhoPair(shared, other, task));
    }
  }
  PerPair(state, others);
  const QDistanceSolver::Stats after = solver.stats();
  state.counters["max_diff_vs_cold"] = max_difference;
  state.counters["pivots_per_lp"] =
      static_cast<double>(after.pivots - before.pivots) / std::max(1L, after.lps - before.lps);
  state.counters["hand_starts_per_pair"] =
      static_cast<double>(after.hand_starts - before.hand_starts) /
      std::max(1.0, static_cast<double>(state.iterations()) * others.size());
}

// Row of pairs, all six tasks per pair: cold (one TaskRhoLp call per pair) and warm.
void BM_RhoPairRowAllTasksCold(benchmark::State& state) {
  const std::vector<WrenchMatrix> row = PairRow();
  for (auto _ : state) {
    for (const WrenchMatrix& w : row) benchmark::DoNotOptimize(TaskRhoLp(w, Tasks()));
  }
  PerPair(state, row);
}

void BM_RhoPairRowAllTasksWarm(benchmark::State& state) {
  const std::vector<WrenchMatrix> row = PairRow();
  QDistanceSolver solver;
  for (auto _ : state) {
    for (const WrenchMatrix& w : row) benchmark::DoNotOptimize(solver.Rho(w, Tasks()));
  }
  PerPair(state, row);
}

// Cold pivots per LP along the row, for comparison with the warm counter.
void BM_RhoPairRowColdPivots(benchmark::State& state) {
  const std::vector<WrenchMatrix> row = PairRow();
  const Task& task = Tasks()[3];
  QDistanceSolver::Stats total;
  for (auto _ : state) {
    total = QDistanceSolver::Stats();
    for (const WrenchMatrix& w : row) {
      QDistanceSolver solver;  // a fresh solver per pair: cold
      benchmark::DoNotOptimize(solver.Rho(w, task));
      total.pivots += solver.stats().pivots;
      total.lps += solver.stats().lps;
    }
  }
  PerPair(state, row);
  state.counters["pivots_per_lp"] = static_cast<double>(total.pivots) / std::max(1L, total.lps);
}

// Clp on the same row, T4: a new ClpSimplex per LP (cold), and one ClpSimplex along the
// row (warm: row bounds changed between vertices, hand 2's columns between pairs).
void BM_ClpPairRowCold(benchmark::State& state) {
  const std::vector<WrenchMatrix> row = PairRow();
  const Task& task = Tasks()[3];
  for (auto _ : state) {
    for (const WrenchMatrix& w : row) {
      double max_gauge = 0.0;
      for (Eigen::Index k = 0; k < task.vertices.cols(); ++k) {
        ClpGauge clp(w);
        max_gauge = std::max(max_gauge, clp.Gauge(task.vertices.col(k)));
      }
      benchmark::DoNotOptimize(max_gauge);
    }
  }
  PerPair(state, row);
}

void BM_ClpPairRowWarm(benchmark::State& state) {
  const std::vector<WrenchMatrix> row = PairRow();
  const Task& task = Tasks()[3];
  double max_difference = 0.0;
  {
    ClpGauge clp(row[0]);
    for (const WrenchMatrix& w : row) {
      clp.ReplaceColumns(w, 56);
      max_difference =
          std::max(max_difference, std::abs(ClpRhoFromGauges(&clp, task) - TaskRhoLp(w, task)));
    }
  }
  ClpGauge clp(row[0]);
  for (auto _ : state) {
    for (const WrenchMatrix& w : row) {
      clp.ReplaceColumns(w, 56);
      benchmark::DoNotOptimize(ClpRhoFromGauges(&clp, task));
    }
  }
  PerPair(state, row);
  state.counters["max_diff_vs_ours"] = max_difference;
}

// Clp, one task (T4) on one grasp: cold (a new ClpSimplex per vertex LP) and warm (one
// ClpSimplex for the 16 vertex LPs, as our simplex does within one call).
void BM_ClpRhoOneTaskCold(benchmark::State& state) {
  const WrenchMatrix w = SetFor(state);
  const Task& task = Tasks()[3];
  for (auto _ : state) {
    double max_gauge = 0.0;
    for (Eigen::Index k = 0; k < task.vertices.cols(); ++k) {
      ClpGauge clp(w);
      max_gauge = std::max(max_gauge, clp.Gauge(task.vertices.col(k)));
    }
    benchmark::DoNotOptimize(max_gauge);
  }
}

void BM_ClpRhoOneTaskWarm(benchmark::State& state) {
  const WrenchMatrix w = SetFor(state);
  const Task& task = Tasks()[3];
  for (auto _ : state) {
    ClpGauge clp(w);
    benchmark::DoNotOptimize(ClpRhoFromGauges(&clp, task));
  }
}

void BM_EvaluateGraspAllTasks(benchmark::State& state) {
  const WrenchMatrix w = SetFor(state);
  for (auto _ : state) benchmark::DoNotOptimize(EvaluateGrasp(w, Tasks()));
}

void BM_DistancePlusNonClosure(benchmark::State& state) {
  WrenchMatrix w = SetFor(state);
  w.colwise() += Eigen::Matrix<double, 6, 1>::Constant(0.5);  // push 0 outside
  for (auto _ : state) benchmark::DoNotOptimize(TaskDistancePlus(w, Tasks()[0]));
}

// Baseline: the full hull with GraspIt!'s options, facets collected.
void BM_FullHullGraspIt(benchmark::State& state) {
  const WrenchMatrix w = SetFor(state);
  HullFacets facets;
  for (auto _ : state) {
    benchmark::DoNotOptimize(internal::RunQhull(w, "Qx QJ C-0.0001", &facets));
  }
  state.counters["facets"] = static_cast<double>(facets.offsets.size());
}

// Alternatives for the epsilon hull: qhull's default merging (what ComputeEpsilon tries
// first), triangulated, and joggle only.
void BM_HullOptions(benchmark::State& state, const char* options) {
  const WrenchMatrix w = SetFor(state);
  internal::HullRun run;
  for (auto _ : state) benchmark::DoNotOptimize(run = internal::RunQhull(w, options, nullptr));
  state.counters["ok"] = run.ok;
  state.counters["facets"] = run.num_facets;
}

void Sizes(benchmark::internal::Benchmark* b) {
  for (int kind : {0, 1}) {
    for (int contacts : {6, 10, 14}) b->Args({contacts, kind});
  }
  b->ArgNames({"contacts", "box"})->Unit(benchmark::kMicrosecond);
}

BENCHMARK(BM_Epsilon)->Apply(Sizes);
BENCHMARK(BM_EpsilonFullHull)->Apply(Sizes);
BENCHMARK(BM_EpsilonActiveSet)->Apply(Sizes);
BENCHMARK(BM_EpsilonExpanding)->Apply(Sizes);
BENCHMARK(BM_QhullOfSupportSet)->Apply(Sizes);
BENCHMARK(BM_EpsilonRandomSets)
    ->Arg(6)
    ->Arg(10)
    ->Arg(14)
    ->ArgName("contacts")
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RhoOneTask)->Apply(Sizes);
BENCHMARK(BM_RhoAllTasks)->Apply(Sizes);
BENCHMARK(BM_RhoAllTasksSeparately)->Apply(Sizes);
BENCHMARK(BM_RhoAllTasksSeparatelyWarm)->Apply(Sizes);
BENCHMARK(BM_ClpRhoOneTaskCold)->Apply(Sizes);
BENCHMARK(BM_ClpRhoOneTaskWarm)->Apply(Sizes);
BENCHMARK(BM_RhoPairRowCold)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RhoPairRowColdPivots)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RhoPairRowWarm)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RhoPairRowShared)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RhoPairRowAllTasksCold)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RhoPairRowAllTasksWarm)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ClpPairRowCold)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ClpPairRowWarm)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_EvaluateGraspAllTasks)->Apply(Sizes);
BENCHMARK(BM_DistancePlusNonClosure)->Apply(Sizes);
BENCHMARK(BM_FullHullGraspIt)->Apply(Sizes);
BENCHMARK_CAPTURE(BM_HullOptions, default_merge, "")->Apply(Sizes);
BENCHMARK_CAPTURE(BM_HullOptions, Q0_no_merge, "Q0")->Apply(Sizes);
BENCHMARK_CAPTURE(BM_HullOptions, QJ, "QJ")->Apply(Sizes);

}  // namespace
}  // namespace cograsp

BENCHMARK_MAIN();
