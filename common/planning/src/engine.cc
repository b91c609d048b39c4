#include "cograsp/planning/engine.h"

#include <algorithm>
#include <functional>
#include <limits>
#include <optional>
#include <stdexcept>

namespace cograsp {
namespace {

// The wrenches of @p grasps side by side, in their order; with @p support, also the
// element-wise max of their support tables.
WrenchMatrix Unite(const std::vector<const Hypothesis*>& grasps, SupportTable* support = nullptr) {
  int columns = 0;
  for (const Hypothesis* g : grasps) columns += static_cast<int>(g->wrenches.cols());
  WrenchMatrix united(6, columns);
  if (support) *support = grasps.front()->support;
  int at = 0;
  for (const Hypothesis* g : grasps) {
    united.middleCols(at, g->wrenches.cols()) = g->wrenches;
    at += static_cast<int>(g->wrenches.cols());
    if (support) *support = support->cwiseMax(g->support);
  }
  return united;
}

}  // namespace

CachedOracle::CachedOracle(const GraspMetric& metric, WorkerPool* pool)
    : metric_(metric), pool_(pool) {}

void CachedOracle::ForEach(std::size_t n, const std::function<void(int)>& body) const {
  if (pool_ && n > 1) {
    pool_->ParallelFor(static_cast<int>(n), body);
  } else {
    for (int m = 0; m < static_cast<int>(n); ++m) body(m);
  }
}

JointQuality CachedOracle::Compute(const Tuple& tuple) const {
  std::vector<const Hand*> hands;
  std::vector<const Hypothesis*> grasps;
  Entries(tuple, &hands, &grasps);
  const std::size_t fixed = ContextEntries();
  for (std::size_t a = 0; a < grasps.size(); ++a) {
    for (std::size_t b = std::max(a + 1, fixed); b < grasps.size(); ++b) {
      const std::optional<bool> cached =
          a >= fixed ? CachedCompatible(tuple, a - fixed, b - fixed) : std::nullopt;
      const bool collide =
          cached ? !*cached
                 : grasps[a] == grasps[b] ||
                       HypothesesCollide(*hands[a], *grasps[a], *hands[b], *grasps[b]);
      if (collide) return InfeasibleQuality();
    }
  }
  return metric_.Evaluate(Unite(grasps));
}

double CachedOracle::BoundOf(const std::vector<const Hypothesis*>& grasps,
                             const SupportTable* extra) const {
  SupportTable h = extra ? *extra : grasps.front()->support;
  for (const Hypothesis* g : grasps) h = h.cwiseMax(g->support);
  return metric_.UpperBound(h);
}

JointQuality CachedOracle::Evaluate(const Tuple& tuple) const {
  return EvaluateBatch({tuple}).front();
}

std::vector<JointQuality> CachedOracle::EvaluateBatch(const std::vector<Tuple>& tuples) const {
  std::vector<JointQuality> out(tuples.size());
  std::vector<int> missing;
  std::vector<Tuple> keys(tuples.size());
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (std::size_t k = 0; k < tuples.size(); ++k) {
      keys[k] = Key(tuples[k]);
      const auto it = cache_.find(keys[k]);
      if (it == cache_.end()) {
        missing.push_back(static_cast<int>(k));
      } else {
        out[k] = it->second;
      }
    }
  }
  auto compute = [&](int m) {
    const std::size_t k = static_cast<std::size_t>(missing[static_cast<std::size_t>(m)]);
    out[k] = Compute(keys[k]);
  };
  ForEach(missing.size(), compute);
  std::lock_guard<std::mutex> lock(mutex_);
  for (int m : missing) {
    const std::size_t k = static_cast<std::size_t>(m);
    if (cache_.emplace(keys[k], out[k]).second) ++evaluated_;
  }
  return out;
}

std::vector<double> CachedOracle::TighterUpperBounds(const std::vector<Tuple>& tuples,
                                                     double target) const {
  std::vector<double> out(tuples.size());
  std::vector<BoundDirection> found(tuples.size());
  std::vector<BoundDirection> hints;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    hints = hints_;
  }
  auto bound = [&](int k) {
    std::vector<const Hand*> hands;
    std::vector<const Hypothesis*> grasps;
    Entries(tuples[static_cast<std::size_t>(k)], &hands, &grasps);
    SupportTable h;
    const WrenchMatrix united = Unite(grasps, &h);
    out[static_cast<std::size_t>(k)] =
        metric_.RefinedUpperBound(united, h, target, hints, &found[static_cast<std::size_t>(k)]);
  };
  ForEach(tuples.size(), bound);
  // The newest directions that bounded below the target come first.
  std::vector<BoundDirection> next;
  for (std::size_t k = tuples.size(); k-- > 0 && next.size() < kBoundHints;) {
    if (found[k].vertex < 0 || !(out[k] < target)) continue;
    const bool known = std::any_of(next.begin(), next.end(), [&](const BoundDirection& d) {
      return d.vertex == found[k].vertex && d.u == found[k].u;
    });
    if (!known) next.push_back(found[k]);
  }
  for (const BoundDirection& d : hints) {
    if (next.size() >= kBoundHints) break;
    const bool known = std::any_of(next.begin(), next.end(), [&](const BoundDirection& e) {
      return e.vertex == d.vertex && e.u == d.u;
    });
    if (!known) next.push_back(d);
  }
  std::lock_guard<std::mutex> lock(mutex_);
  hints_ = std::move(next);
  return out;
}

std::vector<Tuple> CachedOracle::SubKeys(const Tuple& key) const {
  std::vector<Tuple> subs;
  if (key.size() < 2) return subs;
  // Entry e can go when the slots after it are interchangeable (the later entries move
  // up one slot): every entry in an own-hand oracle, the last one always.
  std::size_t first = key.size() - 1;
  while (first > 0 && Interchangeable(static_cast<int>(first) - 1, static_cast<int>(first)))
    --first;
  for (std::size_t e = first; e < key.size(); ++e) {
    if (e > first && key[e] == key[e - 1]) continue;  // the same sub-key as entry e - 1
    Tuple sub = key;
    sub.erase(sub.begin() + static_cast<std::ptrdiff_t>(e));
    subs.push_back(Key(sub));
  }
  return subs;
}

double CachedOracle::BoundWithStarts(const Tuple& key,
                                     const std::vector<const std::vector<KeptGauge>*>& known,
                                     std::vector<KeptGauge>* keep) const {
  std::vector<const Hand*> hands;
  std::vector<const Hypothesis*> grasps;
  Entries(key, &hands, &grasps);
  SupportTable h;
  const WrenchMatrix united = Unite(grasps, &h);
  std::vector<int> offset(grasps.size(), 0);
  for (std::size_t a = 1; a < grasps.size(); ++a) {
    offset[a] = offset[a - 1] + static_cast<int>(grasps[a - 1]->wrenches.cols());
  }
  const int vertices = static_cast<int>(metric_.load_vertices().cols());
  // Vertex v starts from the sub-key's optimum with the least gauge (the nearest one): its
  // basis stays primal feasible with the added columns.
  std::vector<VertexGauge> starts;
  if (!known.empty()) starts.resize(static_cast<std::size_t>(vertices));
  for (int v = 0; v < vertices && !known.empty(); ++v) {
    const KeptGauge* best = nullptr;
    for (const std::vector<KeptGauge>* sub : known) {
      const KeptGauge& g = (*sub)[static_cast<std::size_t>(v)];
      if (g.optimal && (best == nullptr || g.gauge < best->gauge)) best = &g;
    }
    if (best == nullptr) continue;
    VertexGauge& start = starts[static_cast<std::size_t>(v)];
    bool mapped = true;
    for (int r = 0; r < 6 && mapped; ++r) {
      const auto a = std::find(grasps.begin(), grasps.end(), best->columns[r].first);
      mapped = a != grasps.end();
      if (mapped) {
        start.basis[static_cast<std::size_t>(r)] =
            offset[static_cast<std::size_t>(a - grasps.begin())] + best->columns[r].second;
      }
    }
    start.optimal = mapped;
    start.inverse = best->inverse;
  }
  std::vector<VertexGauge> gauges;
  const double bound = metric_.VertexUpperBound(united, starts, &gauges);
  keep->clear();
  if (static_cast<int>(gauges.size()) != vertices) return std::min(metric_.UpperBound(h), bound);
  keep->resize(gauges.size());
  for (std::size_t v = 0; v < gauges.size(); ++v) {
    (*keep)[v].optimal = gauges[v].optimal;
    (*keep)[v].gauge = gauges[v].gauge;
    (*keep)[v].inverse = gauges[v].inverse;
    if (!gauges[v].optimal) continue;
    for (int r = 0; r < 6; ++r) {
      const int column = gauges[v].basis[static_cast<std::size_t>(r)];
      std::size_t a = 0;
      while (a + 1 < grasps.size() && offset[a + 1] <= column) ++a;
      (*keep)[v].columns[static_cast<std::size_t>(r)] = {grasps[a], column - offset[a]};
    }
  }
  return std::min(metric_.UpperBound(h), bound);
}

std::vector<double> CachedOracle::VertexUpperBounds(const std::vector<Tuple>& tuples) const {
  if (!metric_.has_vertex_bound()) return JointQualityOracle::VertexUpperBounds(tuples);
  std::vector<double> out(tuples.size());
  std::vector<Tuple> keys(tuples.size());
  std::vector<int> missing;
  std::vector<std::vector<Tuple>> subs;  // per missing key
  std::vector<Tuple> singles;            // sub-keys of one entry with no optima kept yet
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (std::size_t k = 0; k < tuples.size(); ++k) {
      keys[k] = Key(tuples[k]);
      const auto value = cache_.find(keys[k]);
      if (value != cache_.end()) {
        out[k] = value->second.rho;
        continue;
      }
      const auto bound = vertex_bounds_.find(keys[k]);
      if (bound != vertex_bounds_.end()) {
        out[k] = bound->second;
        continue;
      }
      missing.push_back(static_cast<int>(k));
      subs.push_back(SubKeys(keys[k]));
      for (const Tuple& sub : subs.back()) {
        if (sub.size() == 1 && vertex_gauges_.count(sub) == 0 &&
            std::find(singles.begin(), singles.end(), sub) == singles.end()) {
          singles.push_back(sub);
        }
      }
    }
  }
  // The one-entry sub-keys' own LPs (cold; one hypothesis's wrenches, with the context).
  std::vector<std::vector<KeptGauge>> single_gauges(singles.size());
  ForEach(singles.size(), [&](int m) {
    const std::size_t s = static_cast<std::size_t>(m);
    BoundWithStarts(singles[s], {}, &single_gauges[s]);
  });
  // Per missing key, the optima of its sub-keys, all known before the batch, so that the
  // bound of a key does not depend on the batch or the thread count.
  std::vector<std::vector<const std::vector<KeptGauge>*>> known(missing.size());
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (std::size_t s = 0; s < singles.size(); ++s) {
      if (!single_gauges[s].empty())
        vertex_gauges_.emplace(singles[s], std::move(single_gauges[s]));
    }
    for (std::size_t m = 0; m < missing.size(); ++m) {
      for (const Tuple& sub : subs[m]) {
        const auto kept = vertex_gauges_.find(sub);
        if (kept != vertex_gauges_.end()) known[m].push_back(&kept->second);
      }
    }
  }
  std::vector<std::vector<KeptGauge>> found(missing.size());
  ForEach(missing.size(), [&](int m) {
    const std::size_t i = static_cast<std::size_t>(m);
    out[static_cast<std::size_t>(missing[i])] =
        BoundWithStarts(keys[static_cast<std::size_t>(missing[i])], known[i], &found[i]);
  });
  std::lock_guard<std::mutex> lock(mutex_);
  for (std::size_t m = 0; m < missing.size(); ++m) {
    const std::size_t k = static_cast<std::size_t>(missing[m]);
    if (vertex_bounds_.emplace(keys[k], out[k]).second) ++vertex_bounded_;
    if (!found[m].empty()) vertex_gauges_.emplace(keys[k], std::move(found[m]));
  }
  return out;
}

namespace {

// True when two sets hold the same hypotheses for the same hand, so that every
// joint quality is symmetric in them.
bool SameHypotheses(const HypothesisSet& a, const HypothesisSet& b) {
  if (&a == &b) return true;
  // The same hand model loaded twice (e.g. once per agent by the referee over
  // DDS) is the same hand: its checksum covers its YAML and URDF bytes and its link meshes.
  const bool same_hand = a.hand == b.hand || (a.hand && b.hand && !a.hand->checksum().empty() &&
                                              a.hand->checksum() == b.hand->checksum());
  if (!same_hand || a.items.size() != b.items.size()) return false;
  for (std::size_t i = 0; i < a.items.size(); ++i) {
    const Hypothesis& x = a.items[i];
    const Hypothesis& y = b.items[i];
    if (x.pose != y.pose || x.state.joints.size() != y.state.joints.size() ||
        x.state.joints != y.state.joints || x.wrenches.cols() != y.wrenches.cols() ||
        x.wrenches != y.wrenches) {
      return false;
    }
  }
  return true;
}

}  // namespace

TrueHandsOracle::TrueHandsOracle(std::vector<const HypothesisSet*> sets, const GraspMetric& metric,
                                 WorkerPool* pool)
    : CachedOracle(metric, pool), sets_(std::move(sets)) {
  class_of_.resize(sets_.size());
  for (std::size_t s = 0; s < sets_.size(); ++s) {
    class_of_[s] = static_cast<int>(s);
    for (std::size_t t = 0; t < s; ++t) {
      if (class_of_[t] == static_cast<int>(t) && SameHypotheses(*sets_[t], *sets_[s])) {
        class_of_[s] = static_cast<int>(t);
        break;
      }
    }
  }
}

bool TrueHandsOracle::Interchangeable(int slot_a, int slot_b) const {
  const int m = static_cast<int>(class_of_.size());
  if (slot_a < 0 || slot_b < 0 || slot_a >= m || slot_b >= m) return slot_a == slot_b;
  return class_of_[static_cast<std::size_t>(slot_a)] == class_of_[static_cast<std::size_t>(slot_b)];
}

Tuple TrueHandsOracle::Key(const Tuple& tuple) const {
  Tuple key = tuple;
  const std::size_t n = std::min(tuple.size(), class_of_.size());
  std::vector<int> values;
  for (std::size_t c = 0; c < n; ++c) {
    if (class_of_[c] != static_cast<int>(c)) continue;  // not the first slot of its class.
    values.clear();
    for (std::size_t s = c; s < n; ++s) {
      if (class_of_[s] == static_cast<int>(c)) values.push_back(tuple[s]);
    }
    if (values.size() < 2) continue;
    std::sort(values.begin(), values.end());
    std::size_t v = 0;
    for (std::size_t s = c; s < n; ++s) {
      if (class_of_[s] == static_cast<int>(c)) key[s] = values[v++];
    }
  }
  return key;
}

void TrueHandsOracle::UpperBoundsOfNext(const Tuple& prefix, std::vector<double>* out) const {
  const std::size_t slot = prefix.size();
  if (slot >= sets_.size()) throw std::out_of_range("TrueHandsOracle: too many slots");
  const std::vector<Hypothesis>& next = sets_[slot]->items;
  out->resize(next.size());
  if (prefix.empty()) {
    for (std::size_t j = 0; j < next.size(); ++j) (*out)[j] = metric_.UpperBound(next[j].support);
    return;
  }
  SupportTable h = sets_[0]->items.at(static_cast<std::size_t>(prefix[0])).support;
  for (std::size_t s = 1; s < slot; ++s) {
    h = h.cwiseMax(sets_[s]->items.at(static_cast<std::size_t>(prefix[s])).support);
  }
  for (std::size_t j = 0; j < next.size(); ++j)
    (*out)[j] = metric_.UpperBoundOfMax(h, next[j].support);
}

int TrueHandsOracle::SlotSize(int slot) const {
  return slot < static_cast<int>(sets_.size()) ? static_cast<int>(sets_[slot]->items.size()) : 0;
}

void TrueHandsOracle::Entries(const Tuple& tuple, std::vector<const Hand*>* hands,
                              std::vector<const Hypothesis*>* grasps) const {
  if (tuple.size() > sets_.size()) throw std::out_of_range("TrueHandsOracle: too many slots");
  for (std::size_t s = 0; s < tuple.size(); ++s) {
    hands->push_back(sets_[s]->hand);
    grasps->push_back(&sets_[s]->items.at(static_cast<std::size_t>(tuple[s])));
  }
}

double TrueHandsOracle::UpperBound(const Tuple& tuple) const {
  std::vector<const Hand*> hands;
  std::vector<const Hypothesis*> grasps;
  Entries(tuple, &hands, &grasps);
  return BoundOf(grasps);
}

double TrueHandsOracle::UpperBoundOfCompletions(const Tuple& prefix, int total_slots) const {
  std::vector<const Hand*> hands;
  std::vector<const Hypothesis*> grasps;
  Entries(prefix, &hands, &grasps);
  const int depth = static_cast<int>(prefix.size());
  SupportTable h = SupportTable::Constant(GraspMetric::Directions().cols(),
                                          -std::numeric_limits<double>::infinity());
  for (const Hypothesis* g : grasps) h = h.cwiseMax(g->support);
  for (int s = depth; s < total_slots; ++s) {
    const HypothesisSet& set = *sets_[static_cast<std::size_t>(s)];
    SupportTable envelope =
        SupportTable::Constant(h.size(), -std::numeric_limits<double>::infinity());
    bool any = false;
    for (int j = 0; j < static_cast<int>(set.items.size()); ++j) {
      bool fits = true;
      for (int a = 0; a < depth && fits; ++a)
        fits = Compatible(a, prefix[static_cast<std::size_t>(a)], s, j);
      if (!fits) continue;
      envelope = envelope.cwiseMax(set.items[static_cast<std::size_t>(j)].support);
      any = true;
    }
    if (!any) return 0.0;  // every completion collides: rho 0.
    h = h.cwiseMax(envelope);
  }
  return metric_.UpperBound(h);
}

void TrueHandsOracle::ComputeCompatibility() const {
  const int m = static_cast<int>(sets_.size());
  compatible_.assign(static_cast<std::size_t>(m * m), {});
  struct Job {
    int a, b;
  };
  std::vector<Job> jobs;
  for (int a = 0; a < m; ++a) {
    for (int b = a + 1; b < m; ++b) jobs.push_back({a, b});
  }
  for (const Job& job : jobs) {
    const HypothesisSet& sa = *sets_[static_cast<std::size_t>(job.a)];
    const HypothesisSet& sb = *sets_[static_cast<std::size_t>(job.b)];
    const int na = static_cast<int>(sa.items.size()), nb = static_cast<int>(sb.items.size());
    std::vector<std::uint8_t>& table = compatible_[static_cast<std::size_t>(job.a * m + job.b)];
    // Slots of the same classes as an earlier job's hold the same hypotheses: same table.
    const int ca = class_of_[static_cast<std::size_t>(job.a)];
    const int cb = class_of_[static_cast<std::size_t>(job.b)];
    const auto same = std::find_if(jobs.begin(), jobs.end(), [&](const Job& o) {
      return class_of_[static_cast<std::size_t>(o.a)] == ca &&
             class_of_[static_cast<std::size_t>(o.b)] == cb;
    });
    if (same->a != job.a || same->b != job.b) {
      table = compatible_[static_cast<std::size_t>(same->a * m + same->b)];
      continue;
    }
    table.assign(static_cast<std::size_t>(na * nb), 0);
    // One class: the table is symmetric (the same test both ways); half is computed.
    const bool symmetric = ca == cb;
    auto row = [&](int i) {
      const Hypothesis& x = sa.items[static_cast<std::size_t>(i)];
      for (int j = symmetric ? i : 0; j < nb; ++j) {
        const Hypothesis& y = sb.items[static_cast<std::size_t>(j)];
        const std::uint8_t fits = !(&x == &y || HypothesesCollide(*sa.hand, x, *sb.hand, y));
        table[static_cast<std::size_t>(i * nb + j)] = fits;
        if (symmetric) table[static_cast<std::size_t>(j * nb + i)] = fits;
      }
    };
    if (pool()) {
      pool()->ParallelFor(na, row);
    } else {
      for (int i = 0; i < na; ++i) row(i);
    }
  }
}

bool TrueHandsOracle::Compatible(int slot_a, int i, int slot_b, int j) const {
  std::call_once(compatibility_once_, [this] { ComputeCompatibility(); });
  if (slot_a == slot_b) return true;
  if (slot_a > slot_b) {
    std::swap(slot_a, slot_b);
    std::swap(i, j);
  }
  const int m = static_cast<int>(sets_.size());
  const int nb = static_cast<int>(sets_[static_cast<std::size_t>(slot_b)]->items.size());
  return compatible_[static_cast<std::size_t>(slot_a * m + slot_b)]
                    [static_cast<std::size_t>(i * nb + j)] != 0;
}

OwnHandOracle::OwnHandOracle(const HypothesisSet* own, std::vector<const Hypothesis*> context,
                             const GraspMetric& metric, WorkerPool* pool)
    : CachedOracle(metric, pool),
      own_(own),
      context_(std::move(context)),
      compatible_(own->items.size() * own->items.size()) {}

bool OwnHandOracle::Compatible(int slot_a, int i, int slot_b, int j) const {
  if (slot_a == slot_b) return true;
  if (i == j) return false;    // one pose, two hands.
  if (i > j) std::swap(i, j);  // Compute checks a sorted key's entries in this order.
  const std::size_t n = own_->items.size();
  std::atomic<std::uint8_t>& known =
      compatible_.at(static_cast<std::size_t>(i) * n + static_cast<std::size_t>(j));
  std::uint8_t state = known.load(std::memory_order_relaxed);
  if (state == 0) {
    const bool collide = HypothesesCollide(*own_->hand, own_->items[static_cast<std::size_t>(i)],
                                           *own_->hand, own_->items[static_cast<std::size_t>(j)]);
    state = collide ? 2 : 1;
    known.store(state, std::memory_order_relaxed);
  }
  return state == 1;
}

int OwnHandOracle::SlotSize(int) const { return static_cast<int>(own_->items.size()); }

Tuple OwnHandOracle::Key(const Tuple& tuple) const {
  Tuple key = tuple;
  std::sort(key.begin(), key.end());
  return key;
}

void OwnHandOracle::Entries(const Tuple& tuple, std::vector<const Hand*>* hands,
                            std::vector<const Hypothesis*>* grasps) const {
  for (const Hypothesis* c : context_) {
    hands->push_back(own_->hand);
    grasps->push_back(c);
  }
  for (int i : tuple) {
    hands->push_back(own_->hand);
    grasps->push_back(&own_->items.at(static_cast<std::size_t>(i)));
  }
}

std::optional<bool> OwnHandOracle::CachedCompatible(const Tuple& tuple, std::size_t a,
                                                    std::size_t b) const {
  return Compatible(static_cast<int>(a), tuple[a], static_cast<int>(b), tuple[b]);
}

void OwnHandOracle::UpperBoundsOfNext(const Tuple& prefix, std::vector<double>* out) const {
  const std::vector<Hypothesis>& next = own_->items;
  out->resize(next.size());
  std::vector<const Hand*> hands;
  std::vector<const Hypothesis*> grasps;
  Entries(prefix, &hands, &grasps);
  if (grasps.empty()) {
    for (std::size_t j = 0; j < next.size(); ++j) (*out)[j] = metric_.UpperBound(next[j].support);
    return;
  }
  SupportTable h = grasps.front()->support;
  for (const Hypothesis* g : grasps) h = h.cwiseMax(g->support);
  for (std::size_t j = 0; j < next.size(); ++j) {
    (*out)[j] = metric_.UpperBoundOfMax(h, next[j].support);
  }
}

double OwnHandOracle::UpperBound(const Tuple& tuple) const {
  std::vector<const Hand*> hands;
  std::vector<const Hypothesis*> grasps;
  Entries(tuple, &hands, &grasps);
  return BoundOf(grasps);
}

double OwnHandOracle::UpperBoundOfCompletions(const Tuple& prefix, int total_slots) const {
  std::vector<const Hand*> hands;
  std::vector<const Hypothesis*> grasps;
  Entries(prefix, &hands, &grasps);
  if (static_cast<int>(prefix.size()) >= total_slots) return BoundOf(grasps);
  return BoundOf(grasps, &own_->envelope);
}

}  // namespace cograsp
