#pragma once
/// @file The observation model of DESIGN §7: what a later agent sees of an
/// earlier agent's executed grasp.

#include <cstdint>
#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "cograsp/planning/trial.h"
#include "cograsp/quality/contact.h"

namespace cograsp {

class Object;

/// A noisy palm pose: position + N(0, sigma_p^2 I); orientation rotated by an
/// angle ~ N(0, sigma_r) about a uniformly random axis (in the object frame).
Eigen::Isometry3d SampleObservedPose(const Eigen::Isometry3d& X_OP_true,
                                     const ObservationSpec& noise, std::mt19937_64* rng);

/// Noisy contacts: each position + N(0, sigma_c^2 I), projected back onto the
/// object's surface, with the surface's inward normal there. Friction and cone
/// edges are kept.
std::vector<Contact> SampleObservedContacts(const std::vector<Contact>& contacts_true,
                                            const Object& object, const ObservationSpec& noise,
                                            std::mt19937_64* rng);

/// The generator for agent @p recipient's observation of agent @p observed
/// (indices in turn order) in a trial with seed @p trial_seed: one independent
/// stream per (observed, recipient), the same in one process and over DDS.
std::mt19937_64 ObservationStream(std::uint64_t trial_seed, int observed, int recipient);

}  // namespace cograsp
