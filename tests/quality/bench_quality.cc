/// @file Speed of the grasp-quality library on wrench sets of two-hand size
/// (6, 10, 14 contacts x 8 edges): epsilon, rho for one task and for all six tasks,
/// d+ (non-closure), and the full qhull hull under GraspIt!'s options as the baseline.
/// Run: bench_quality --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <random>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "cograsp/quality/quality.h"
#include "cograsp/quality/report.h"
#include "hull.h"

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
  std::vector<Contact> contacts;
  for (int i = 0; i < num_contacts; ++i) {
    Contact c;
    const double side = i % 2 == 0 ? 1.0 : -1.0;
    const double x = -0.11 + 0.22 * (i / 2) / std::max(1, num_contacts / 2 - 1);
    c.position = Eigen::Vector3d(x, 0.05 * side, i % 4 < 2 ? 0.047 : 0.02);
    c.normal = Eigen::Vector3d(0, -side, 0);
    c.friction = 0.4;
    contacts.push_back(c);
  }
  return PrimitiveWrenches(contacts, frame);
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
BENCHMARK(BM_EpsilonRandomSets)->Arg(6)->Arg(10)->Arg(14)->ArgName("contacts")
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RhoOneTask)->Apply(Sizes);
BENCHMARK(BM_RhoAllTasks)->Apply(Sizes);
BENCHMARK(BM_RhoAllTasksSeparately)->Apply(Sizes);
BENCHMARK(BM_EvaluateGraspAllTasks)->Apply(Sizes);
BENCHMARK(BM_DistancePlusNonClosure)->Apply(Sizes);
BENCHMARK(BM_FullHullGraspIt)->Apply(Sizes);
BENCHMARK_CAPTURE(BM_HullOptions, default_merge, "")->Apply(Sizes);
BENCHMARK_CAPTURE(BM_HullOptions, Q0_no_merge, "Q0")->Apply(Sizes);
BENCHMARK_CAPTURE(BM_HullOptions, QJ, "QJ")->Apply(Sizes);

}  // namespace
}  // namespace cograsp

BENCHMARK_MAIN();
