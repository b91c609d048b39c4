// Auto-grasp time per pose for the Barrett hand on each shipped object (DESIGN §5.2
// target: <= 5 ms). Run: build/tests/model/bench_model --benchmark_repetitions=5
//   --benchmark_report_aggregates_only=true   (the median row is the figure).
#include <cmath>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "cograsp/model/grasp.h"
#include "cograsp/test_support/support.h"

namespace cograsp {
namespace {

// Palm poses facing the object centre from a ring of directions around each
// principal axis, at a stand-off of R_max + 0.02 m, with four rolls; the hand is
// then closed where it stands (AutoGrasp) or first moved to contact (Approach).
std::vector<Eigen::Isometry3d> RingPoses(const Object& object) {
  std::vector<Eigen::Isometry3d> poses;
  const double standoff = 0.6 * object.obb().half_extents.maxCoeff();
  for (int axis = 0; axis < 3; ++axis) {
    for (int k = 0; k < 8; ++k) {
      const double angle = 2 * M_PI * k / 8;
      Eigen::Vector3d dir = Eigen::Vector3d::Zero();
      dir[(axis + 1) % 3] = std::cos(angle);
      dir[(axis + 2) % 3] = std::sin(angle);
      for (int roll = 0; roll < 4; ++roll) {
        // Palm +z points from the pose toward the centre.
        const Eigen::Vector3d z = -dir;
        const Eigen::Vector3d helper = std::abs(z.x()) < 0.9 ? Eigen::Vector3d::UnitX()
                                                             : Eigen::Vector3d::UnitY();
        const Eigen::Vector3d x = (helper - helper.dot(z) * z).normalized();
        Eigen::Matrix3d R;
        R << x, z.cross(x), z;
        Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
        X.linear() = R * Eigen::AngleAxisd(M_PI / 4 * roll, Eigen::Vector3d::UnitZ());
        const double reach = std::abs(dir.dot(object.obb().half_extents.cwiseProduct(dir.cwiseSign()))) + 0.10;
        X.translation() = object.center() + std::max(reach, standoff) * dir;
        poses.push_back(X);
      }
    }
  }
  return poses;
}

void RunGrasps(benchmark::State& state, const std::string& object_file, bool approach) {
  const Object object = LoadObject(test::ConfigPath(object_file));
  const Hand hand = LoadHand(test::ConfigPath("hands/barrett_bh8_280.yaml"));
  const std::vector<Eigen::Isometry3d> poses = RingPoses(object);
  size_t i = 0, contacts = 0;
  for (auto _ : state) {
    const Eigen::Isometry3d& X = poses[i++ % poses.size()];
    const GraspResult r = approach ? ApproachAndGrasp(hand, object, X) : AutoGrasp(hand, object, X);
    contacts += r.contacts.size();
    benchmark::DoNotOptimize(r);
  }
  state.counters["contacts_per_pose"] =
      benchmark::Counter(static_cast<double>(contacts) / static_cast<double>(state.iterations()));
  state.counters["poses"] = static_cast<double>(poses.size());
}

void BM_AutoGraspBox(benchmark::State& s) { RunGrasps(s, "objects/box.yaml", false); }
void BM_ApproachAndGraspBox(benchmark::State& s) { RunGrasps(s, "objects/box.yaml", true); }
BENCHMARK(BM_AutoGraspBox)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ApproachAndGraspBox)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace cograsp

BENCHMARK_MAIN();
