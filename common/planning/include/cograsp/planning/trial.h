#pragma once
/// @file The trial file shared by cograsp-plan, the referee and the agents.

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "cograsp/config/config_error.h"
#include "cograsp/config/config_path.h"
#include "cograsp/planning/strategy.h"

namespace cograsp {

/// A bad trial file: the message is one line, "FILE: trial.key: problem".
class TrialError : public ConfigError {
 public:
  using ConfigError::ConfigError;
};

/// What an agent learns of another's executed grasp (DESIGN §7).
enum class ObservationModel : std::uint8_t {
  kPose,      ///< noisy palm pose; the observer places its own hand there and closes it.
  kContacts,  ///< noisy contact points projected onto the surface, with its normals.
};

/// "pose" or "contacts".
const char* ToString(ObservationModel model);

/// Noise of observations.
struct ObservationSpec {
  ObservationModel model = ObservationModel::kPose;
  double sigma_position = 0.005;     ///< sigma_p, metres, per axis.
  double sigma_rotation_deg = 2.0;   ///< sigma_r, degrees, angle about a uniform axis.
  double sigma_contact = 0.003;      ///< sigma_c, metres (contacts model).
};

/// One agent of the team: an id and the hand file it runs.
struct AgentSpec {
  std::string id;         ///< unique within the trial.
  std::string hand_path;  ///< resolved hand YAML path.
  /// Turn index whose pre-planning seed this agent uses; -1: by TrialSpec::preplan_seed
  /// (set from DDS messages, where an agent does not know the others' hand files).
  int preplan_seed_agent = -1;
};

/// Which pre-planner generates hypotheses, and its parameters.
struct PreplannerSpec {
  std::string kind = "primitive";  ///< "primitive" or "trajectory".
  int rings = 6;                   ///< trajectory: rings per principal axis.
  int samples_per_ring = 16;       ///< trajectory: poses per ring.
  int rolls = 4;                   ///< trajectory: rolls about the approach axis.
  /// Both: after each approach to contact, the hand backs off each of these
  /// distances (m, >= 0) along its approach axis and closes (Miller et al.'s
  /// stand-offs); 0 closes in contact. Every closed grasp is a candidate.
  std::vector<double> standoffs = {0.0, 0.01, 0.02, 0.04, 0.06};
  /// Both: sampling density, > 0. Multiplies the samples along each sampled
  /// dimension (primitive: grid points per face axis, radial directions and axis
  /// points of cylinders; trajectory: rings and samples per ring), rounded, >= 1.
  double density = 1.0;
  /// Seeded sampling (issue 11 item 3): when true, the primitive planner shifts each
  /// face's grid by a uniform draw within +-1/2 of its spacing along each face axis
  /// and turns each cylinder's and sphere's directions by a uniform phase, from the
  /// agent's pre-planning seed. False (default): the fixed grid of DESIGN §5.3. The
  /// trajectory planner's ring phases are always drawn from the seed.
  bool jitter = false;
  /// The object's placement in the frame the sampling pattern is laid out in
  /// (PlacementOf; set by TrialPreplanner, never read from files): yaw (rad) about
  /// the object's up axis +Y through its centroid, then an offset (m).
  double placement_yaw = 0.0;
  std::array<double, 3> placement_offset = {0.0, 0.0, 0.0};  ///< metres, object frame.
};

/// Ranges of the object's random placement per trial (issue 11 item 3): yaw about +Y
/// uniform in [-yaw_deg, yaw_deg], offset uniform in [-offset_m, offset_m] along x and
/// along z (the horizontal plane; gravity is -Y). 0 and 0 (default): the nominal pose.
struct PlacementSpec {
  double yaw_deg = 0.0;   ///< half-range of the yaw, degrees, in [0, 180].
  double offset_m = 0.0;  ///< half-range of each horizontal offset, metres, >= 0.

  /// True when the trial places the object at a random pose.
  bool random() const { return yaw_deg > 0.0 || offset_m > 0.0; }
};

/// A drawn placement.
struct ObjectPlacement {
  double yaw = 0.0;                            ///< radians about +Y through the centroid.
  std::array<double, 3> offset = {0.0, 0.0, 0.0};  ///< metres, (x, 0, z).
};

/// How agents' pre-planning seeds are chosen (issue 11 item 4).
enum class PreplanSeed : std::uint8_t {
  kPerAgent,  ///< every agent its own stream (DeriveSeed with its index).
  kShared,    ///< agents with the same hand file share the first such agent's seed,
              ///< so identical hands get identical hypotheses (the paper's G1 = G2).
};

/// Time-outs of the distributed run (seconds).
struct TimeoutSpec {
  double discovery = 30.0;  ///< waiting for the agents to appear and be ready.
  double preplan = 120.0;   ///< an agent's pre-planning.
  double turn = 60.0;       ///< one agent's post-planning turn.
};

/// A whole trial (see config/trials/*.yaml and docs in common/planning/README.md).
struct TrialSpec {
  std::string source;               ///< the file it came from.
  std::string id;                   ///< trial id.
  std::string object_path;          ///< resolved object YAML or mesh.
  std::string metric;               ///< a task name, or "NTS" for epsilon.
  Method method = Method::kDE;      ///< DI | DA | DE (GO is always computed).
  double ps = 0.5;                  ///< P_S of DE, in (0, 1].
  std::uint64_t seed = 0;           ///< every random draw derives from it.
  int hypotheses = 60;              ///< N kept per agent.
  PreplannerSpec preplanner;        ///< sampler and its parameters.
  PreplanSeed preplan_seed = PreplanSeed::kPerAgent;  ///< "per_agent" or "shared".
  ObservationSpec observation;      ///< noise model.
  PlacementSpec placement;          ///< ranges of the object's placement (default: none).
  std::vector<AgentSpec> agents;    ///< in turn order; at least two, unique ids.
  int monte_carlo_samples = 64;     ///< rollouts per candidate when 2+ agents remain.
  bool prune = true;                ///< branch and bound (exact either way).
  std::string tasks_path;           ///< the task library (default config/tasks.yaml).
  TimeoutSpec timeouts;             ///< distributed run only.

  /// True when the metric is epsilon (NTS).
  bool metric_is_epsilon() const { return metric == "NTS"; }
};

/// The whole text of the trial file at @p path.
/// @throws TrialError "PATH: file: cannot be read".
std::string ReadTrialText(const std::string& path);

/// Loads and validates a trial (ReadTrialText, then ParseTrial).
/// @throws TrialError naming file and key.
TrialSpec LoadTrial(const std::string& path);

/// Parses a trial from YAML text; @p source names it in errors and anchors
/// relative paths (ResolveConfigPath). The trial id and agent ids must be safe ids
/// (cograsp/config/safe_id.h). @throws TrialError.
TrialSpec ParseTrial(const std::string& yaml_text, const std::string& source);

/// The seed of an independent stream for a purpose and two indices
/// (SplitMix64 of the trial seed mixed with them).
std::uint64_t DeriveSeed(std::uint64_t trial_seed, std::uint64_t purpose, std::uint64_t a,
                         std::uint64_t b = 0);

/// The pre-planning seed of agent @p agent_index of @p trial: DeriveSeed(seed,
/// kSeedPreplan, k) with k = the agent's index (per_agent) or the index of the first
/// agent with the same hand file (shared).
std::uint64_t PreplanSeedOf(const TrialSpec& trial, int agent_index);
/// The turn index whose seed PreplanSeedOf uses for @p agent_index.
int PreplanSeedAgent(const TrialSpec& trial, int agent_index);

/// "per_agent" or "shared".
const char* ToString(PreplanSeed mode);

/// The object's placement in @p trial: drawn from DeriveSeed(seed, kSeedPlacement, 0)
/// within trial.placement (the nominal pose when the ranges are 0). Shared by every
/// agent: it is the scene, not a hand's sampling.
ObjectPlacement PlacementOf(const TrialSpec& trial);

/// trial.preplanner with the drawn placement (PlacementOf) filled in: the spec every
/// pre-planner of the trial is made from (MakePrePlanner), so that cache keys
/// (PrePlanner::signature) carry the placement.
PreplannerSpec TrialPreplanner(const TrialSpec& trial);

/// Purposes of derived seeds.
enum SeedPurpose : std::uint64_t {
  kSeedPreplan = 1,      ///< a = agent index.
  kSeedObservation = 2,  ///< a = observed agent index, b = recipient agent index.
  kSeedRollouts = 3,     ///< a = deciding agent index.
  kSeedPlacement = 4,    ///< a = 0 (one placement per trial).
};

}  // namespace cograsp
