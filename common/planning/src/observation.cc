#include "cograsp/planning/observation.h"

#include <cmath>

#include "cograsp/model/object.h"

namespace cograsp {
namespace {

// Three N(0, 1) draws, taken in one fixed order: z first, then y, then x. (The
// order in which a constructor's arguments are evaluated is unspecified: GCC
// takes them right to left, clang left to right, so drawing inside one call
// would give each compiler's programs other observations from the same seed.
// z-y-x is the order every record so far was computed with, by GCC builds.)
Eigen::Vector3d StandardNormal3(std::normal_distribution<double>* n, std::mt19937_64* rng) {
  const double z = (*n)(*rng);
  const double y = (*n)(*rng);
  const double x = (*n)(*rng);
  return Eigen::Vector3d(x, y, z);
}

// A unit vector uniformly distributed on the sphere.
Eigen::Vector3d UniformAxis(std::mt19937_64* rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  for (;;) {
    const Eigen::Vector3d v = StandardNormal3(&n, rng);
    const double norm = v.norm();
    if (norm > 1e-12) return v / norm;
  }
}

// A vector of independent N(0, sigma^2) components (zero when sigma == 0,
// but the draws are still taken so that streams stay aligned).
Eigen::Vector3d GaussianVector(double sigma, std::mt19937_64* rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return sigma * StandardNormal3(&n, rng);
}

}  // namespace

Eigen::Isometry3d SampleObservedPose(const Eigen::Isometry3d& X_OP_true,
                                     const ObservationSpec& noise, std::mt19937_64* rng) {
  const Eigen::Vector3d dp = GaussianVector(noise.sigma_position, rng);
  const Eigen::Vector3d axis = UniformAxis(rng);
  std::normal_distribution<double> n(0.0, 1.0);
  const double angle = n(*rng) * noise.sigma_rotation_deg * M_PI / 180.0;
  Eigen::Isometry3d X_OP = Eigen::Isometry3d::Identity();
  const Eigen::Quaterniond R_true(X_OP_true.rotation());
  X_OP.linear() =
      (Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis)) * R_true).normalized().toRotationMatrix();
  X_OP.translation() = X_OP_true.translation() + dp;
  return X_OP;
}

std::vector<Contact> SampleObservedContacts(const std::vector<Contact>& contacts_true,
                                            const Object& object, const ObservationSpec& noise,
                                            std::mt19937_64* rng) {
  std::vector<Contact> seen;
  seen.reserve(contacts_true.size());
  for (const Contact& c : contacts_true) {
    const Eigen::Vector3d noisy = c.position + GaussianVector(noise.sigma_contact, rng);
    const SurfacePoint s = object.ClosestPoint(noisy);
    Contact o;  // a fresh contact: the observer does not see the true tangent.
    o.position = s.position;
    o.normal = s.normal;
    o.friction = c.friction;
    o.cone_edges = c.cone_edges;
    seen.push_back(o);
  }
  return seen;
}

std::mt19937_64 ObservationStream(std::uint64_t trial_seed, int observed, int recipient) {
  return std::mt19937_64(DeriveSeed(trial_seed, kSeedObservation,
                                    static_cast<std::uint64_t>(observed),
                                    static_cast<std::uint64_t>(recipient)));
}

}  // namespace cograsp
