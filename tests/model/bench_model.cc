// Grasp-simulation time per pose for the Barrett hand on each shipped object
// (DESIGN §5.2 target: auto-grasp <= 5 ms per pose). Run from the build tree:
//   tests/model/bench_model
// The median_ms_per_pose counters are the figures recorded in common/model/README.md.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "cograsp/model/grasp.h"
#include "cograsp/test_support/support.h"

namespace cograsp {
namespace {

// Start poses on rings around the object's three principal axes (16 directions per
// ring, 4 rolls), palm +z toward the centre, outside the object's bounding sphere.
std::vector<Eigen::Isometry3d> RingStarts(const Object& object) {
  std::vector<Eigen::Isometry3d> poses;
  const double standoff = object.max_radius() + 0.15;
  for (int axis = 0; axis < 3; ++axis) {
    for (int k = 0; k < 16; ++k) {
      const double angle = 2 * M_PI * k / 16;
      Eigen::Vector3d dir = Eigen::Vector3d::Zero();
      dir[(axis + 1) % 3] = std::cos(angle);
      dir[(axis + 2) % 3] = std::sin(angle);
      const Eigen::Vector3d z = -dir;
      const Eigen::Vector3d a = Eigen::Vector3d::Unit(axis);
      const Eigen::Vector3d x = (a - a.dot(z) * z).normalized();
      Eigen::Matrix3d R;
      R << x, z.cross(x), z;
      for (int roll = 0; roll < 4; ++roll) {
        Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
        X.linear() = R * Eigen::AngleAxisd(M_PI / 4 * roll, Eigen::Vector3d::UnitZ());
        X.translation() = object.center() + standoff * dir;
        poses.push_back(X);
      }
    }
  }
  return poses;
}

struct Fixture {
  Object object;
  Hand hand;
  std::vector<Eigen::Isometry3d> starts;   // far poses for ApproachAndGrasp
  std::vector<Eigen::Isometry3d> grasps;   // approached poses (status ok) for AutoGrasp
};

Fixture MakeFixture(const std::string& object_file) {
  Fixture f{LoadObject(test::ConfigPath(object_file)),
            LoadHand(test::ConfigPath("hands/barrett_bh8_280.yaml")), {}, {}};
  f.starts = RingStarts(f.object);
  for (const Eigen::Isometry3d& X : f.starts) {
    const GraspResult r = ApproachAndGrasp(f.hand, f.object, X);
    if (r.status == GraspStatus::kOk) f.grasps.push_back(r.state.X_OP);
  }
  return f;
}

// Each benchmark iteration simulates every pose once, timing each; the counters give
// the per-pose median, mean and maximum over all iterations (milliseconds).
void Run(benchmark::State& state, const std::string& object_file, bool approach) {
  static std::map<std::string, Fixture> fixtures;
  if (!fixtures.count(object_file)) fixtures.emplace(object_file, MakeFixture(object_file));
  const Fixture& f = fixtures.at(object_file);
  const std::vector<Eigen::Isometry3d>& poses = approach ? f.starts : f.grasps;
  std::vector<double> times_ms;
  size_t contacts = 0;
  for (auto _ : state) {
    for (const Eigen::Isometry3d& X : poses) {
      const auto start = std::chrono::steady_clock::now();
      const GraspResult r = approach ? ApproachAndGrasp(f.hand, f.object, X)
                                     : AutoGrasp(f.hand, f.object, X);
      const auto stop = std::chrono::steady_clock::now();
      times_ms.push_back(std::chrono::duration<double, std::milli>(stop - start).count());
      contacts += r.contacts.size();
      benchmark::DoNotOptimize(r);
    }
  }
  std::vector<double> sorted = times_ms;
  std::sort(sorted.begin(), sorted.end());
  double sum = 0.0;
  for (double t : sorted) sum += t;
  state.counters["poses"] = static_cast<double>(poses.size());
  state.counters["median_ms_per_pose"] = sorted[sorted.size() / 2];
  state.counters["mean_ms_per_pose"] = sum / static_cast<double>(sorted.size());
  state.counters["max_ms_per_pose"] = sorted.back();
  state.counters["contacts_per_pose"] =
      static_cast<double>(contacts) / static_cast<double>(sorted.size());
}

void BM_AutoGrasp_Box(benchmark::State& s) { Run(s, "objects/box.yaml", false); }
void BM_AutoGrasp_Aeroplane(benchmark::State& s) { Run(s, "objects/aeroplane.yaml", false); }
void BM_ApproachAndGrasp_Box(benchmark::State& s) { Run(s, "objects/box.yaml", true); }
void BM_ApproachAndGrasp_Aeroplane(benchmark::State& s) { Run(s, "objects/aeroplane.yaml", true); }
BENCHMARK(BM_AutoGrasp_Box)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_AutoGrasp_Aeroplane)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_ApproachAndGrasp_Box)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_ApproachAndGrasp_Aeroplane)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace
}  // namespace cograsp

BENCHMARK_MAIN();
