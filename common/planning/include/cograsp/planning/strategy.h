#pragma once
/// @file Post-planning strategies of DESIGN §6 as pure functions over a
/// JointQualityOracle: GO, DI, DA and DE, for two agents and for M agents.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "cograsp/planning/joint_quality.h"

namespace cograsp {

/// Switches shared by every search.
struct SearchOptions {
  bool prune = true;  ///< use upper bounds to skip tuples that cannot win (exact either way).
  int batch = 64;     ///< tuples evaluated per parallel batch.
};

/// The best tuple and how much work finding it took.
struct TupleChoice {
  Tuple tuple;                 ///< one index per slot.
  JointQuality quality;        ///< its joint quality.
  long evaluations = 0;        ///< tuples evaluated exactly.
  long candidates = 0;         ///< tuples in the search space.
};

/// Exact arg-max of the joint quality over every tuple of @p num_slots slots
/// (slot s ranges over oracle.SlotSize(s)). One slot: the best single choice (DI
/// of the first agent, the best response of any agent given its context). Two or
/// more: GO, by branch and bound on the oracle's bounds when options.prune.
///
/// Ties (the contract; pruned and unpruned searches return the same tuple):
///  1. larger rho;
///  2. at equal rho, larger signed quality (RanksAbove). When every option scores
///     rho 0 this prefers an option that is collision-free (with the other slots
///     and with the observed grasps of an agent's context: see OwnHandOracle for
///     what collides) over every colliding one, then the one nearest to closure;
///  3. the lexicographically lowest tuple.
/// Three or more slots: pairs the oracle reports incompatible (Compatible) are
/// never evaluated: such tuples are collisions, the lowest rank. With pruning,
/// of the tuples that differ by a permutation over interchangeable slots
/// (Interchangeable) only the ascending one is evaluated: the others have its
/// value and are lexicographically higher. A tuple is evaluated only when its
/// TighterUpperBounds bound can still reach the best found.
TupleChoice ArgMaxTuple(const JointQualityOracle& oracle, int num_slots,
                        const SearchOptions& options = {});

/// How an agent models the agents still to come (DESIGN §6).
enum class FutureModel : std::uint8_t {
  kUniform,      ///< DA: each later agent uses one of my hypotheses, uniformly.
  kGeometric,    ///< DE: each later agent picks well; its k-th best works w.p. P_S(1-P_S)^(k-1).
};

/// Parameters of an expectation over later agents.
struct ExpectationOptions {
  FutureModel model = FutureModel::kUniform;
  double success_probability = 0.5;  ///< P_S (DE only), in (0, 1].
  int monte_carlo_samples = 64;      ///< rollouts per candidate when 2+ agents remain.
  std::uint64_t seed = 0;            ///< seeds the rollouts.
  SearchOptions search;
};

/// An agent's choice by expectation over later agents.
struct ExpectationChoice {
  int index = -1;                 ///< the chosen own hypothesis.
  double expected_quality = 0.0;  ///< its expected joint quality.
  long evaluations = 0;           ///< joint qualities evaluated exactly.
  bool exact = true;              ///< false when Monte Carlo rollouts were used.
  int samples = 0;                ///< rollouts per candidate (0 when exact).
  /// Monte Carlo only (0 when exact): Hoeffding's bound on |estimate - expectation|
  /// of each candidate, rho_max sqrt(ln(2/delta) / (2 S)) with delta =
  /// kMonteCarloDelta, S = samples and rho_max the oracle's bound on every
  /// completion (the rollout values lie in [0, rho_max]).
  double error_bound = 0.0;
};

/// The failure probability delta of ExpectationChoice::error_bound.
inline constexpr double kMonteCarloDelta = 0.05;

/// The DA/DE choice of an agent with @p later_agents agents after it (>= 1).
/// Slot 0 of @p oracle is the agent's own choice, slots 1..later_agents the
/// stand-ins for later agents, all over the agent's own hypotheses. Exact for one
/// later agent; seeded Monte Carlo rollouts (common random numbers) for more.
ExpectationChoice ChooseByExpectation(const JointQualityOracle& oracle, int later_agents,
                                      const ExpectationOptions& options);

/// Exact DA value of row i of a 2-slot oracle: (1/N) sum_j Q(i, j).
double ExpectedUniform(const std::vector<JointQuality>& row);

/// Exact DE value of one row: sum_k P_S (1-P_S)^(k-1) Q(i, w_k), Q(i, w_k) decreasing.
double ExpectedGeometric(std::vector<double> row_rho, double success_probability);

/// The strategies an agent may run.
enum class Method : std::uint8_t { kDI, kDA, kDE };

/// "DI", "DA", "DE".
const char* ToString(Method method);

/// Parses "DI", "DA" or "DE". @throws std::invalid_argument otherwise.
Method ParseMethod(const std::string& text);

/// What a PostPlanner needs to decide for one agent.
struct PostPlanningProblem {
  const JointQualityOracle* oracle = nullptr;  ///< own hypotheses + observed context.
  int later_agents = 0;                        ///< agents still to act after this one.
  ExpectationOptions expectation;              ///< P_S, rollouts, seed, pruning.
};

/// The decision of one agent.
struct PostPlanningDecision {
  int index = -1;            ///< chosen own hypothesis.
  double score = 0.0;        ///< the value the strategy maximised.
  long evaluations = 0;      ///< joint qualities evaluated.
  bool exact = true;         ///< false when a Monte Carlo estimate was maximised.
  int samples = 0;           ///< Monte Carlo rollouts per candidate, 0 if exact.
  double error_bound = 0.0;  ///< Monte Carlo: ExpectationChoice::error_bound; 0 if exact.
};

/// One decentralized post-planning strategy (OMPL style: a new strategy is one
/// new subclass). The last agent always maximises the joint quality with what
/// it observed, whatever the strategy.
class PostPlanner {
 public:
  virtual ~PostPlanner() = default;
  /// The strategy's name ("DI", "DA", "DE").
  virtual std::string name() const = 0;
  /// The agent's choice.
  virtual PostPlanningDecision Choose(const PostPlanningProblem& problem) const = 0;
};

/// DI, DA or DE.
std::unique_ptr<PostPlanner> MakePostPlanner(Method method);

}  // namespace cograsp
