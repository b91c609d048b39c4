// Exact arg-max over tuples by branch and bound (DESIGN §6 GO, §9).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <queue>
#include <stdexcept>

#include "cograsp/planning/strategy.h"
#include "pruning.h"

namespace cograsp {
namespace {

// A candidate tuple with the bound on its quality.
struct Candidate {
  double bound;
  Tuple tuple;
};

// Tracks the best (quality, tuple) under the ranking of DESIGN §4.5.
class BestTracker {
 public:
  void Offer(const Tuple& tuple, const JointQuality& quality) {
    if (!has_ || RanksAbove(quality, best_.quality) ||
        (!RanksAbove(best_.quality, quality) && tuple < best_.tuple)) {
      best_.tuple = tuple;
      best_.quality = quality;
      has_ = true;
    }
  }
  // True when a tuple whose rho is at most @p bound cannot beat the best.
  bool Dominates(double bound) const { return has_ && CannotReach(bound, best_.quality); }
  // True when some bound can dominate (the best is force closure).
  bool CanPrune() const { return has_ && best_.quality.rho > 0.0; }
  double best_rho() const { return has_ ? best_.quality.rho : 0.0; }
  // True when nothing feasible was found: collisions (all tied) decide by index.
  bool OnlyCollisions() const { return !has_ || best_.quality.status == JointStatus::kCollision; }
  TupleChoice& best() { return best_; }

 private:
  TupleChoice best_;
  bool has_ = false;
};

// Drops from @p tuples those whose tighter bounds cannot reach the best.
void DropByTighterBounds(const JointQualityOracle& oracle, const BestTracker& tracker,
                         std::vector<Tuple>* tuples) {
  if (!tracker.CanPrune() || tuples->empty()) return;
  const std::vector<double> bounds = oracle.TighterUpperBounds(*tuples, tracker.best_rho());
  std::size_t kept = 0;
  for (std::size_t k = 0; k < tuples->size(); ++k) {
    if (tracker.Dominates(bounds[k])) continue;
    if (kept != k) (*tuples)[kept] = std::move((*tuples)[k]);
    ++kept;
  }
  tuples->resize(kept);
}

// Evaluates @p tuples (after the tighter bounds when pruning) and offers them.
void EvaluateAndOffer(const JointQualityOracle& oracle, bool prune, std::vector<Tuple>* tuples,
                      BestTracker* tracker, long* evaluations) {
  if (prune) DropByTighterBounds(oracle, *tracker, tuples);
  if (tuples->empty()) return;
  const std::vector<JointQuality> values = oracle.EvaluateBatch(*tuples);
  *evaluations += static_cast<long>(tuples->size());
  for (std::size_t k = 0; k < tuples->size(); ++k) tracker->Offer((*tuples)[k], values[k]);
}

// Pruned GO over two slots: the table bounds of every pair in one flat array
// (one UpperBoundsOfNext per row), then the pairs in decreasing bound order,
// sorted a chunk at a time, evaluated in batches until the next bound cannot
// reach the best. Interchangeable slots: only pairs i <= j.
void ScanPairs(const JointQualityOracle& oracle, const SearchOptions& options, BestTracker* tracker,
               long* evaluations) {
  const int n0 = oracle.SlotSize(0), n1 = oracle.SlotSize(1);
  const bool ascending = oracle.Interchangeable(0, 1);
  std::vector<double> bounds(static_cast<std::size_t>(n0) * static_cast<std::size_t>(n1));
  std::vector<double> row;
  for (int i = 0; i < n0; ++i) {
    oracle.UpperBoundsOfNext({i}, &row);
    std::copy(row.begin(), row.end(), bounds.begin() + static_cast<std::ptrdiff_t>(i) * n1);
  }
  std::vector<std::int64_t> order;
  order.reserve(bounds.size());
  for (int i = 0; i < n0; ++i) {
    for (int j = ascending ? i : 0; j < n1; ++j) order.push_back(std::int64_t{i} * n1 + j);
  }
  const auto higher = [&bounds](std::int64_t a, std::int64_t b) {
    const double x = bounds[static_cast<std::size_t>(a)], y = bounds[static_cast<std::size_t>(b)];
    return x > y || (x == y && a < b);
  };
  const auto dominated = [&](std::int64_t k) {
    return tracker->Dominates(bounds[static_cast<std::size_t>(k)]);
  };
  const std::size_t batch = static_cast<std::size_t>(std::max(1, options.batch));
  const std::size_t chunk = std::max<std::size_t>(16 * batch, 4096);
  std::size_t begin = 0;
  bool done = false;
  while (!done && begin < order.size()) {
    if (tracker->CanPrune()) {
      order.erase(std::remove_if(order.begin() + static_cast<std::ptrdiff_t>(begin), order.end(),
                                 dominated),
                  order.end());
    }
    const std::size_t end = std::min(order.size(), begin + chunk);
    std::partial_sort(order.begin() + static_cast<std::ptrdiff_t>(begin),
                      order.begin() + static_cast<std::ptrdiff_t>(end), order.end(), higher);
    std::size_t next = begin;
    while (!done && next < end) {
      std::vector<Tuple> tuples;
      while (next < end && tuples.size() < batch) {
        const std::int64_t k = order[next];
        if (dominated(k)) {
          done = true;  // sorted: nothing after it can win either.
          break;
        }
        tuples.push_back({static_cast<int>(k / n1), static_cast<int>(k % n1)});
        ++next;
      }
      EvaluateAndOffer(oracle, true, &tuples, tracker, evaluations);
    }
    begin = end;
  }
}

// Evaluates sorted candidates in batches until the rest cannot win.
void Scan(const JointQualityOracle& oracle, std::vector<Candidate>* candidates,
          const SearchOptions& options, BestTracker* tracker, long* evaluations) {
  if (options.prune) {
    std::stable_sort(candidates->begin(), candidates->end(),
                     [](const Candidate& a, const Candidate& b) { return a.bound > b.bound; });
  }
  const std::size_t batch = static_cast<std::size_t>(std::max(1, options.batch));
  std::size_t next = 0;
  while (next < candidates->size()) {
    std::vector<Tuple> tuples;
    while (next < candidates->size() && tuples.size() < batch) {
      const Candidate& c = (*candidates)[next];
      if (options.prune && tracker->Dominates(c.bound)) {
        next = candidates->size();  // sorted: nothing after can win either.
        break;
      }
      tuples.push_back(c.tuple);
      ++next;
    }
    if (tuples.empty()) break;
    EvaluateAndOffer(oracle, options.prune, &tuples, tracker, evaluations);
  }
}

// Depth-first branch and bound over slots; the last slot is scanned in batches.
void Search(const JointQualityOracle& oracle, int num_slots, const SearchOptions& options,
            Tuple* prefix, BestTracker* tracker, long* evaluations) {
  const int slot = static_cast<int>(prefix->size());
  const int size = oracle.SlotSize(slot);
  if (slot + 1 == num_slots) {
    std::vector<Candidate> leaves;
    leaves.reserve(size);
    for (int i = 0; i < size; ++i) {
      Tuple t = *prefix;
      t.push_back(i);
      const double bound = options.prune ? oracle.UpperBound(t) : 0.0;
      leaves.push_back({bound, std::move(t)});
    }
    Scan(oracle, &leaves, options, tracker, evaluations);
    return;
  }
  std::vector<Candidate> branches;
  for (int i = 0; i < size; ++i) {
    Tuple t = *prefix;
    t.push_back(i);
    const double bound = options.prune ? oracle.UpperBoundOfCompletions(t, num_slots) : 0.0;
    branches.push_back({bound, std::move(t)});
  }
  if (options.prune) {
    std::stable_sort(branches.begin(), branches.end(),
                     [](const Candidate& a, const Candidate& b) { return a.bound > b.bound; });
  }
  for (Candidate& branch : branches) {
    if (options.prune && tracker->Dominates(branch.bound)) break;
    Search(oracle, num_slots, options, &branch.tuple, tracker, evaluations);
  }
}

// A node of the best-first search: a prefix (or a whole tuple) and the bound of
// every completion of it.
struct Node {
  double bound;
  Tuple tuple;
};

// Heap order: the highest bound first; among equal bounds the lowest tuple.
struct LowerPriority {
  bool operator()(const Node& a, const Node& b) const {
    if (a.bound != b.bound) return a.bound < b.bound;
    return a.tuple > b.tuple;
  }
};

// True when index i of slot prefix.size() is compatible with every entry of prefix.
bool FitsPrefix(const JointQualityOracle& oracle, const Tuple& prefix, int i) {
  const int slot = static_cast<int>(prefix.size());
  for (int a = 0; a < slot; ++a) {
    if (!oracle.Compatible(a, prefix[static_cast<std::size_t>(a)], slot, i)) return false;
  }
  return true;
}

// For each slot, the last earlier slot interchangeable with it (-1: none).
std::vector<int> PreviousInterchangeable(const JointQualityOracle& oracle, int num_slots) {
  std::vector<int> previous(static_cast<std::size_t>(num_slots), -1);
  for (int s = 1; s < num_slots; ++s) {
    for (int p = s - 1; p >= 0; --p) {
      if (oracle.Interchangeable(p, s)) {
        previous[static_cast<std::size_t>(s)] = p;
        break;
      }
    }
  }
  return previous;
}

// Best-first branch and bound over three or more slots: always expand the open
// prefix of highest bound; a child is kept only if it is compatible with its
// prefix (pairwise collision tables), ascends over interchangeable slots, and
// its bound can still reach the best; whole tuples are evaluated in batches in
// bound order, after their tighter bounds. It stops when the best open bound
// cannot reach the best value found.
void BestFirst(const JointQualityOracle& oracle, int num_slots, const SearchOptions& options,
               BestTracker* tracker, long* evaluations) {
  const std::vector<int> previous = PreviousInterchangeable(oracle, num_slots);
  std::vector<double> leaf_bounds;
  std::priority_queue<Node, std::vector<Node>, LowerPriority> open;
  open.push({std::numeric_limits<double>::infinity(), Tuple{}});
  const std::size_t batch = static_cast<std::size_t>(std::max(1, options.batch));
  const std::size_t full = static_cast<std::size_t>(num_slots);
  while (!open.empty() && !tracker->Dominates(open.top().bound)) {
    if (open.top().tuple.size() == full) {
      std::vector<Tuple> leaves;
      while (!open.empty() && open.top().tuple.size() == full && leaves.size() < batch &&
             !tracker->Dominates(open.top().bound)) {
        leaves.push_back(open.top().tuple);
        open.pop();
      }
      EvaluateAndOffer(oracle, true, &leaves, tracker, evaluations);
      continue;
    }
    const Node node = open.top();
    open.pop();
    const int slot = static_cast<int>(node.tuple.size());
    const int before = previous[static_cast<std::size_t>(slot)];
    const int first = before < 0 ? 0 : node.tuple[static_cast<std::size_t>(before)];
    const bool leaf = static_cast<std::size_t>(slot) + 1 == full;
    if (leaf) oracle.UpperBoundsOfNext(node.tuple, &leaf_bounds);
    for (int i = first; i < oracle.SlotSize(slot); ++i) {
      if (!FitsPrefix(oracle, node.tuple, i)) continue;
      Tuple child = node.tuple;
      child.push_back(i);
      const double bound = leaf ? leaf_bounds[static_cast<std::size_t>(i)]
                                : oracle.UpperBoundOfCompletions(child, num_slots);
      if (tracker->Dominates(bound)) continue;
      open.push({std::min(bound, node.bound), std::move(child)});
    }
  }
}

// The lexicographically lowest tuple with an incompatible pair, in *prefix
// (false when there is none). Used only when no feasible tuple was found: all
// collisions tie, and the lowest tuple wins, skipped or not.
bool LowestIncompatible(const JointQualityOracle& oracle, int num_slots, Tuple* prefix) {
  const int slot = static_cast<int>(prefix->size());
  if (slot == num_slots) return false;
  for (int i = 0; i < oracle.SlotSize(slot); ++i) {
    const bool clash = !FitsPrefix(oracle, *prefix, i);
    prefix->push_back(i);
    if (clash) {
      prefix->resize(static_cast<std::size_t>(num_slots), 0);
      return true;
    }
    if (LowestIncompatible(oracle, num_slots, prefix)) return true;
    prefix->pop_back();
  }
  return false;
}

}  // namespace

TupleChoice ArgMaxTuple(const JointQualityOracle& oracle, int num_slots,
                        const SearchOptions& options) {
  if (num_slots < 1) throw std::invalid_argument("ArgMaxTuple: num_slots < 1");
  long candidates = 1;
  for (int s = 0; s < num_slots; ++s) {
    if (oracle.SlotSize(s) < 1) throw std::invalid_argument("ArgMaxTuple: empty slot");
    candidates *= oracle.SlotSize(s);
  }
  BestTracker tracker;
  long evaluations = 0;
  if (num_slots == 2 && options.prune) {
    ScanPairs(oracle, options, &tracker, &evaluations);
  } else if (num_slots == 2) {
    std::vector<Candidate> pairs;
    pairs.reserve(static_cast<std::size_t>(candidates));
    for (int i = 0; i < oracle.SlotSize(0); ++i) {
      for (int j = 0; j < oracle.SlotSize(1); ++j) {
        Tuple t{i, j};
        const double bound = options.prune ? oracle.UpperBound(t) : 0.0;
        pairs.push_back({bound, std::move(t)});
      }
    }
    Scan(oracle, &pairs, options, &tracker, &evaluations);
  } else if (options.prune && num_slots >= 3) {
    BestFirst(oracle, num_slots, options, &tracker, &evaluations);
    Tuple lowest;
    if (tracker.OnlyCollisions() && LowestIncompatible(oracle, num_slots, &lowest)) {
      tracker.Offer(lowest, InfeasibleQuality());
    }
  } else {
    Tuple prefix;
    Search(oracle, num_slots, options, &prefix, &tracker, &evaluations);
  }
  TupleChoice choice = tracker.best();
  choice.evaluations = evaluations;
  choice.candidates = candidates;
  return choice;
}

}  // namespace cograsp
