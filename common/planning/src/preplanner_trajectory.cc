// Trajectory-based pre-planner (DESIGN §5.3): rings of approach poses around
// each principal axis of the object, palm facing the axis, several rolls.
#include <cmath>

#include "preplanners.h"

namespace cograsp {
namespace {

// Half-width of the box @p obb along unit direction @p d (its support radius).
double SupportRadius(const BoundingBox& obb, const Eigen::Vector3d& d) {
  const Eigen::Matrix3d R = obb.X_OB.rotation();
  double r = 0.0;
  for (int i = 0; i < 3; ++i) r += std::abs(d.dot(R.col(i))) * obb.half_extents[i];
  return r;
}

class TrajectoryPlanner final : public PrePlanner {
 public:
  explicit TrajectoryPlanner(const PreplannerSpec& spec) : spec_(spec) {}
  std::string name() const override { return "trajectory"; }
  std::string signature() const override {
    return "trajectory/v2/rings=" + std::to_string(spec_.rings) +
           "/samples=" + std::to_string(spec_.samples_per_ring) +
           "/rolls=" + std::to_string(spec_.rolls) + SamplingSignature(spec_);
  }
  bool uses_seed() const override { return true; }
  const std::vector<double>& standoffs() const override { return spec_.standoffs; }

  std::vector<ApproachCandidate> Propose(const Object& object, const Hand& hand,
                                         std::mt19937_64* rng) const override {
    ApproachSampler s(hand, object, spec_);
    const BoundingBox& obb = object.obb();
    const Eigen::Matrix3d R = obb.X_OB.rotation();
    std::uniform_real_distribution<double> phase(0.0, 1.0);
    const int rings = Scaled(spec_.rings, spec_.density);
    const int samples = Scaled(spec_.samples_per_ring, spec_.density);
    for (int axis = 0; axis < 3; ++axis) {
      const Eigen::Vector3d a = R.col(axis);
      const Eigen::Vector3d e1 = R.col((axis + 1) % 3), e2 = R.col((axis + 2) % 3);
      for (int ring = 0; ring < rings; ++ring) {
        const double along = ((ring + 0.5) / rings - 0.5) * 2.0 * obb.half_extents[axis];
        const Eigen::Vector3d on_axis = obb.X_OB.translation() + along * a;
        const double offset = phase(*rng);  // a fresh phase per ring
        for (int k = 0; k < samples; ++k) {
          const double th = 2.0 * M_PI * (k + offset) / samples;
          const Eigen::Vector3d radial = std::cos(th) * e1 + std::sin(th) * e2;
          const Eigen::Vector3d target = on_axis + SupportRadius(obb, radial) * radial;
          const Eigen::Vector3d around = a.cross(radial);
          for (int roll = 0; roll < spec_.rolls; ++roll) {
            const double psi = 2.0 * M_PI * roll / spec_.rolls;
            const Eigen::Vector3d thumb = std::cos(psi) * a + std::sin(psi) * around;
            s.Add(target, -radial, thumb, 2.0 * SupportRadius(obb, thumb));
          }
        }
      }
    }
    return s.Take();
  }

 private:
  PreplannerSpec spec_;
};

}  // namespace

std::unique_ptr<PrePlanner> MakeTrajectoryPlanner(const PreplannerSpec& spec) {
  return std::make_unique<TrajectoryPlanner>(spec);
}

}  // namespace cograsp
