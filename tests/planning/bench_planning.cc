// Benchmarks of the planning engine: exact GO with branch and bound against
// brute force, and a whole 2-agent DE trial (DESIGN §9, issue "planning").
//   build/tests/planning/bench_planning --benchmark_repetitions=3
#include <algorithm>
#include <memory>
#include <vector>

#include <sys/resource.h>

#include <benchmark/benchmark.h>

#include "cograsp/planning/engine.h"
#include "cograsp/planning/preplanner.h"
#include "cograsp/planning/trial_session.h"

namespace cograsp {
namespace {

// User + system CPU seconds of the whole process (every thread of the pool), so
// that a figure taken on a loaded machine still says what the work costs.
double ProcessCpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// Two Barrett hypothesis sets of up to 500 on the box, built once.
struct Fixture {
  Fixture()
      : object(LoadObject(COGRASP_SOURCE_DIR "/config/objects/box.yaml")),
        hand(LoadHand(COGRASP_SOURCE_DIR "/config/hands/barrett_bh8_280.yaml")),
        metric(MakeMetric("T3", DefaultTaskLibraryPath())),
        pool(0) {
    PreplannerSpec spec;
    spec.kind = "trajectory";
    const auto planner = MakePrePlanner(spec);
    a = GenerateHypotheses(*planner, hand, object, metric, 500, 1, &pool);
    b = GenerateHypotheses(*planner, hand, object, metric, 500, 2, &pool);
  }
  HypothesisSet Top(const HypothesisSet& set, int n) const {
    HypothesisSet t = set;
    t.items.resize(static_cast<std::size_t>(std::min<int>(n, static_cast<int>(set.items.size()))));
    ComputeEnvelope(&t);
    return t;
  }
  Object object;
  Hand hand;
  GraspMetric metric;
  WorkerPool pool;
  HypothesisSet a, b;
};

Fixture& Shared() {
  static Fixture f;
  return f;
}

void RunGo(benchmark::State& state, bool prune) {
  Fixture& f = Shared();
  const int n = static_cast<int>(state.range(0));
  const HypothesisSet a = f.Top(f.a, n), b = f.Top(f.b, n);
  long evaluated = 0;
  double rho = 0;
  const double cpu0 = ProcessCpuSeconds();
  for (auto _ : state) {
    TrueHandsOracle oracle({&a, &b}, f.metric, &f.pool);
    SearchOptions options;
    options.prune = prune;
    const TupleChoice c = ArgMaxTuple(oracle, 2, options);
    evaluated = oracle.evaluated();
    rho = c.quality.rho;
    benchmark::DoNotOptimize(c);
  }
  const double total = static_cast<double>(a.items.size() * b.items.size());
  state.counters["cpu_s"] = (ProcessCpuSeconds() - cpu0) / static_cast<double>(state.iterations());
  state.counters["pairs"] = total;
  state.counters["evaluated"] = static_cast<double>(evaluated);
  state.counters["fraction"] = static_cast<double>(evaluated) / total;
  state.counters["go_rho"] = rho;
}

void BM_GoBranchAndBound(benchmark::State& state) { RunGo(state, true); }
void BM_GoBruteForce(benchmark::State& state) { RunGo(state, false); }

BENCHMARK(BM_GoBranchAndBound)
    ->Arg(100)
    ->Arg(200)
    ->Arg(500)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_GoBruteForce)->Arg(100)->Arg(200)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_GoBruteForce)->Arg(500)->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();

// A whole 2-agent DE trial on the box with N per agent, pre-planning included.
void BM_DeTrial(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const std::string text = std::string("trial:\n  id: bench\n  object: ") + COGRASP_SOURCE_DIR +
                           "/config/objects/box.yaml\n  metric: T3\n  method: DE\n  ps: 0.5\n"
                           "  seed: 42\n  hypotheses: " +
                           std::to_string(n) +
                           "\n  preplanner: trajectory\n  agents:\n"
                           "    - {id: a1, hand: " COGRASP_SOURCE_DIR
                           "/config/hands/barrett_bh8_280.yaml}\n"
                           "    - {id: a2, hand: " COGRASP_SOURCE_DIR
                           "/config/hands/barrett_bh8_280.yaml}\n";
  const TrialSpec spec = ParseTrial(text, "bench.yaml");
  double go = 0;
  for (auto _ : state) {
    TrialSession trial(spec);
    go = trial.Run().verdict.go.quality.rho;
  }
  state.counters["go_rho"] = go;
}
BENCHMARK(BM_DeTrial)->Arg(200)->Iterations(3)->Unit(benchmark::kSecond)->UseRealTime();

// Teams on the 1.20 m beam: Barrett hypotheses of the primitive planner (one set,
// as every agent of identical hands plans it), built once per N.
struct BeamFixture {
  BeamFixture()
      : object(LoadObject(COGRASP_SOURCE_DIR "/config/objects/beam.yaml")),
        hand(LoadHand(COGRASP_SOURCE_DIR "/config/hands/barrett_bh8_280.yaml")),
        metric(MakeMetric("T4", DefaultTaskLibraryPath())),
        pool(0) {
    PreplannerSpec spec;
    spec.kind = "primitive";
    const auto planner = MakePrePlanner(spec);
    set = GenerateHypotheses(*planner, hand, object, metric, 100, 1, &pool);
  }
  Object object;
  Hand hand;
  GraspMetric metric;
  WorkerPool pool;
  HypothesisSet set;
};

BeamFixture& Beam() {
  static BeamFixture f;
  return f;
}

HypothesisSet TopOf(const HypothesisSet& set, int n) {
  HypothesisSet t = set;
  t.items.resize(static_cast<std::size_t>(std::min<int>(n, static_cast<int>(set.items.size()))));
  ComputeEnvelope(&t);
  return t;
}

// Exact GO over M agents x N hypotheses (args: M, N), best-first branch and bound.
void BM_TeamGo(benchmark::State& state) {
  BeamFixture& f = Beam();
  const int m = static_cast<int>(state.range(0));
  const HypothesisSet set = TopOf(f.set, static_cast<int>(state.range(1)));
  std::vector<const HypothesisSet*> sets(static_cast<std::size_t>(m), &set);
  long evaluated = 0;
  double rho = 0, total = 0;
  const double cpu0 = ProcessCpuSeconds();
  for (auto _ : state) {
    TrueHandsOracle oracle(sets, f.metric, &f.pool);
    const TupleChoice c = ArgMaxTuple(oracle, m);
    evaluated = oracle.evaluated();
    rho = c.quality.rho;
    total = static_cast<double>(c.candidates);
  }
  state.counters["cpu_s"] = (ProcessCpuSeconds() - cpu0) / static_cast<double>(state.iterations());
  state.counters["tuples"] = total;
  state.counters["evaluated"] = static_cast<double>(evaluated);
  state.counters["fraction"] = static_cast<double>(evaluated) / total;
  state.counters["go_rho"] = rho;
}
BENCHMARK(BM_TeamGo)
    ->Args({3, 20})
    ->Args({3, 40})
    ->Args({3, 60})
    ->Args({3, 100})
    ->Args({4, 20})
    ->Args({4, 40})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Agent 1's DE decision with M - 1 agents after it (args: M, N), 64 rollouts;
// the chosen index and its estimate are reported so that runs can be compared.
void BM_TeamDeDecision(benchmark::State& state) {
  BeamFixture& f = Beam();
  const int m = static_cast<int>(state.range(0));
  const HypothesisSet set = TopOf(f.set, static_cast<int>(state.range(1)));
  long evaluated = 0, bounded = 0;
  ExpectationChoice choice;
  const double cpu0 = ProcessCpuSeconds();
  for (auto _ : state) {
    OwnHandOracle oracle(&set, {}, f.metric, &f.pool);
    ExpectationOptions o;
    o.model = FutureModel::kGeometric;
    o.success_probability = 0.5;
    o.monte_carlo_samples = 64;
    o.seed = 1;
    choice = ChooseByExpectation(oracle, m - 1, o);
    evaluated = oracle.evaluated();
    bounded = oracle.vertex_bounded();
    benchmark::DoNotOptimize(choice);
  }
  state.counters["evaluated"] = static_cast<double>(evaluated);
  state.counters["lp_bounds"] = static_cast<double>(bounded);
  state.counters["index"] = choice.index;
  state.counters["estimate"] = choice.expected_quality;
  state.counters["error_bound"] = choice.error_bound;
  state.counters["cpu_s"] = (ProcessCpuSeconds() - cpu0) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_TeamDeDecision)
    ->Args({3, 30})
    ->Args({3, 60})
    ->Args({4, 20})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace cograsp

BENCHMARK_MAIN();
