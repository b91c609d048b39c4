#pragma once
// Internal: the samplers behind MakePrePlanner, one file each, and the helper
// that turns (target point, approach, thumb direction) into start poses.

#include <memory>
#include <vector>

#include "cograsp/planning/preplanner.h"

namespace cograsp {

/// Collects approach candidates: the palm starts a hand's reach (plus margin)
/// back from the target along the approach direction, facing it. Targets and
/// directions are given in the sampling frame S, laid out on the object at its
/// nominal pose; the object stands in S at the spec's placement (PlacementPose),
/// so the candidates are moved into the object frame by X_OS = X_SO^-1.
class ApproachSampler {
 public:
  ApproachSampler(const Hand& hand, const Object& object, const PreplannerSpec& spec);
  /// Adds an approach onto @p target_O along @p approach_O with the thumb along
  /// @p thumb_O, if the object's @p extent along the thumb fits the open hand.
  void Add(const Eigen::Vector3d& target_O, const Eigen::Vector3d& approach_O,
           const Eigen::Vector3d& thumb_O, double extent);
  /// The candidates collected so far.
  std::vector<ApproachCandidate> Take() { return std::move(candidates_); }

 private:
  const Hand& hand_;
  Eigen::Isometry3d X_OS_;
  double standoff_;
  double aperture_;
  std::string preshape_;
  std::vector<ApproachCandidate> candidates_;
};

std::unique_ptr<PrePlanner> MakePrimitivePlanner(const PreplannerSpec& spec);

/// round(density * n), at least 1: a sample count at the spec's density.
int Scaled(int n, double density);

/// The stand-offs, density, jitter and placement part of a planner's signature.
std::string SamplingSignature(const PreplannerSpec& spec);
std::unique_ptr<PrePlanner> MakeTrajectoryPlanner(const PreplannerSpec& spec);

}  // namespace cograsp
