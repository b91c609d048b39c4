// Exact epsilon by an expanding polytope in R^6 (beneath-beyond restricted to the support
// points that the nearest facet asks for). See hull.h and quality/README.md, "How it
// computes".

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "cograsp/quality/quality.h"
#include "hull.h"

namespace cograsp {
namespace internal {

namespace {

using Vector6 = Eigen::Matrix<double, 6, 1>;

// A simplicial facet: six vertices (columns of W), the hyperplane n^T x = b with unit n
// pointing away from the interior point, and the neighbour across each ridge:
// neighbour[s] shares every vertex but vertex[s], and back[s] is the slot of that
// neighbour that points back here (neighbour[s].neighbour[back[s]] is this facet).
struct Facet {
  std::array<int, 6> vertex;
  std::array<int, 6> neighbour = {-1, -1, -1, -1, -1, -1};
  std::array<std::int8_t, 6> back = {-1, -1, -1, -1, -1, -1};
  Vector6 normal;
  double offset = 0.0;
  double height = 0.0;    // offset - normal.interior > 0
  double error = 0.0;     // bound on |normal.v - offset| over the six vertices v
  double distance = 0.0;  // normal.p - offset for the point p of iteration `visit`
  bool alive = true;
  int visit = -1;  // iteration that last tested this facet for visibility
  bool visible = false;
};

using QueueEntry = std::pair<double, int>;  // (offset, facet), least offset on top

// Heap order of the queue: by offset alone (ties in any order).
struct Nearer {
  bool operator()(const QueueEntry& a, const QueueEntry& b) const { return a.first > b.first; }
};

// The buffers of one thread's runs, kept between calls so that a call allocates nothing
// once they have grown.
struct Workspace {
  std::vector<Facet> facets;
  std::vector<int> visible;
  std::vector<std::pair<int, int>> horizon;
  std::vector<QueueEntry> queue;
};

Workspace& ThreadWorkspace() {
  static thread_local Workspace workspace;
  return workspace;
}

class ExpandingPolytope {
 public:
  ExpandingPolytope(const WrenchMatrix& wrenches, double scale, Workspace* workspace)
      : w_(wrenches),
        scale_(scale),
        visible_tol_(kVisibleTolerance * scale),
        facets_(workspace->facets),
        in_polytope_(wrenches.cols(), false),
        visible_(workspace->visible),
        horizon_(workspace->horizon),
        queue_(workspace->queue) {
    facets_.clear();
    queue_.clear();
  }

  // Picks seven affinely independent wrenches greedily (each the farthest from the affine
  // hull of those before). Returns false when all of W lies within
  // kClosureTolerance * scale of a 5-flat, so that epsilon <= that distance.
  bool BuildSimplex(ExpandingPolytopeStats* stats) {
    const int n = static_cast<int>(w_.cols());
    Eigen::Index first = 0;
    w_.colwise().squaredNorm().maxCoeff(&first);
    std::array<int, 7> simplex;
    simplex[0] = static_cast<int>(first);
    Eigen::Matrix<double, 6, Eigen::Dynamic> residual = w_.colwise() - w_.col(first);
    for (int k = 1; k < 7; ++k) {
      Eigen::Index best = 0;
      const double distance = std::sqrt(residual.colwise().squaredNorm().maxCoeff(&best));
      if (distance <= kClosureTolerance * scale_) {
        stats->flat = true;
        return false;
      }
      simplex[k] = static_cast<int>(best);
      const Vector6 q = residual.col(best) / distance;
      residual -= q * (q.transpose() * residual);
    }
    (void)n;
    interior_.setZero();
    for (int v : simplex) {
      interior_ += w_.col(v);
      Mark(v);
    }
    interior_ /= 7.0;
    for (int omit = 0; omit < 7; ++omit) {
      Facet f;
      int slot = 0;
      for (int k = 0; k < 7; ++k) {
        if (k == omit) continue;
        f.vertex[slot] = simplex[k];
        f.neighbour[slot] = k;  // the facet that omits vertex k shares all but simplex[k]
        // ... and its slot of simplex[omit] points back here.
        f.back[slot] = static_cast<std::int8_t>(omit < k ? omit : omit - 1);
        ++slot;
      }
      if (!Hyperplane(&f)) return false;
      facets_.push_back(f);
    }
    for (int j = 0; j < 7; ++j) Push(j);
    return true;
  }

  // Runs the expansion. Returns false when the construction cannot be trusted (a
  // degenerate new facet, a ridge without partner, a support point already a vertex, or a
  // failed surface check); *result is then unset.
  bool Expand(EpsilonResult* result, ExpandingPolytopeStats* stats) {
    const double certificate_tol = kCertificateTolerance * scale_;
    for (int iteration = 0;; ++iteration) {
      if (queue_.empty()) return Fail(stats, "no facet left");
      std::pop_heap(queue_.begin(), queue_.end(), Nearer());
      const int nearest = queue_.back().second;
      queue_.pop_back();
      if (!facets_[nearest].alive) continue;
      const Facet& f = facets_[nearest];
      int support = 0;
      double reach = -std::numeric_limits<double>::infinity();
      for (int i = 0; i < w_.cols(); ++i) {
        const double h = f.normal.dot(w_.col(i));
        if (h > reach) {
          reach = h;
          support = i;
        }
      }
      bound_ = std::min(bound_, reach);
      if (reach <= f.offset + certificate_tol) {
        // Certificate: no wrench beyond the nearest facet, so epsilon(W) <= h_W(n) ~ b; and
        // b ~ epsilon(W) from below once the surface is checked (Encloses).
        stats->iterations = iteration;
        stats->live_facets = 0;
        for (const Facet& g : facets_) stats->live_facets += g.alive;
        if (f.offset <= kClosureTolerance * scale_) {
          *result = EpsilonResult{};
          return true;  // 0 is not strictly inside co(W): no lower bound needed
        }
        if (f.offset > unqueued_) return Fail(stats, "a facet left out of the queue is nearer");
        if (!Encloses()) return Fail(stats, "surface check failed");
        result->force_closure = true;
        result->epsilon = f.offset;
        return true;
      }
      if (in_polytope_[support]) return Fail(stats, "support point is a vertex");
      if (!AddPoint(nearest, support, iteration, stats)) return false;
    }
  }

  void CollectVertices(ExpandingPolytopeStats* stats) const {
    stats->support_set = vertices_;
    stats->facets_created = static_cast<int>(facets_.size());
  }

 private:
  // Relative tolerances (times the largest wrench norm).
  static constexpr double kVisibleTolerance = 1e-11;
  static constexpr double kCertificateTolerance = 1e-10;
  // A facet whose interior point lies closer than this (relative) to its hyperplane is
  // degenerate: its normal is not determined to the accuracy epsilon needs.
  static constexpr double kMinFacetHeight = 1e-9;
  // A facet's vertices lie on its hyperplane to this (relative) accuracy.
  static constexpr double kOnHyperplaneTolerance = 1e-12;
  // Rounding allowance (relative) of one hyperplane computation.
  static constexpr double kRounding = 1e-15;

  // Queues a facet by its offset. A facet farther than the least support value found so
  // far (plus the certificate tolerance) cannot be the nearest facet of the final
  // polytope (its offset is epsilon(P) <= epsilon(W) <= that value), so it is left out;
  // the least offset left out is kept, and the certificate checks the answer against it.
  void Push(int facet) {
    const double offset = facets_[facet].offset;
    if (offset > bound_ + queue_margin_) {
      unqueued_ = std::min(unqueued_, offset);
      return;
    }
    queue_.push_back({offset, facet});
    std::push_heap(queue_.begin(), queue_.end(), Nearer());
  }

  void Mark(int v) {
    in_polytope_[v] = true;
    vertices_.push_back(v);
  }

  bool Fail(ExpandingPolytopeStats* stats, const char* reason) {
    stats->failure = reason;
    return false;
  }

  // Unit normal of the hyperplane through the six vertices, oriented away from the
  // interior point: the five edges from vertex 0 are orthonormalised (modified
  // Gram-Schmidt, twice for accuracy), and the coordinate axis least in their span,
  // projected onto its orthogonal complement, gives the normal.
  bool Hyperplane(Facet* f) const {
    std::array<Vector6, 5> q;
    const Vector6 origin = w_.col(f->vertex[0]);
    for (int k = 0; k < 5; ++k) {
      Vector6 e = w_.col(f->vertex[k + 1]) - origin;
      for (int pass = 0; pass < 2; ++pass) {
        for (int j = 0; j < k; ++j) e -= q[j].dot(e) * q[j];
      }
      const double length = e.norm();
      if (!(length > 0.0)) return false;
      q[k] = e / length;
    }
    Vector6 in_span = Vector6::Zero();
    for (int k = 0; k < 5; ++k) in_span += q[k].cwiseAbs2();
    Eigen::Index axis = 0;
    in_span.minCoeff(&axis);
    Vector6 normal = Vector6::Unit(axis);
    for (int pass = 0; pass < 2; ++pass) {
      for (int k = 0; k < 5; ++k) normal -= q[k].dot(normal) * q[k];
    }
    normal.normalize();
    std::array<double, 6> on;
    double offset = 0.0;
    for (int k = 0; k < 6; ++k) {
      on[k] = normal.dot(w_.col(f->vertex[k]));
      offset += on[k];
    }
    offset /= 6.0;
    double error = 0.0;
    for (int k = 0; k < 6; ++k) error = std::max(error, std::abs(on[k] - offset));
    f->error = error + kRounding * scale_;
    return Orient(normal, offset, f);
  }

  // Stores the hyperplane normal.x = offset in @p f with its normal pointing away from the
  // interior point; false if the interior point is not clearly on one side of it.
  bool Orient(Vector6 normal, double offset, Facet* f) const {
    double height = offset - normal.dot(interior_);
    if (height < 0.0) {
      normal = -normal;
      offset = -offset;
      height = -height;
    }
    if (!(height > kMinFacetHeight * scale_)) return false;
    f->normal = normal;
    f->offset = offset;
    f->height = height;
    return true;
  }

  // The hyperplane through the ridge of g (visible from p) and h (not visible) and p: its
  // normal lies in the span of n_g and n_h, n ~ d_g n_h - d_h n_g with d = n.p - b (the
  // distances found by the visibility walk), and so do its offset and its height over the
  // interior point. Its vertices' residuals are bounded by those of g and h,
  // (|d_g| e_h + |d_h| e_g) / |n| plus rounding; accepted only if that bound is within
  // 1e-12 s and the height clear, else false (then Hyperplane computes it from the
  // vertices). The residuals of the final facets are measured again by the certificate.
  bool HyperplaneThroughRidge(const Facet& g, const Facet& h, Facet* f) const {
    const double d_g = g.distance;
    const double d_h = h.distance;
    Vector6 normal = d_g * h.normal - d_h * g.normal;
    const double length = normal.norm();
    if (!(length > 0.0)) return false;
    const double inverse = 1.0 / length;
    const double rounding = kRounding * scale_;
    const double error =
        (std::abs(d_g) * (h.error + rounding) + std::abs(d_h) * (g.error + rounding)) * inverse;
    if (!(error <= kOnHyperplaneTolerance * scale_)) return false;
    const double height = (d_g * h.height - d_h * g.height) * inverse;
    if (!(height > kMinFacetHeight * scale_)) return false;
    f->normal = normal * inverse;
    f->offset = (d_g * h.offset - d_h * g.offset) * inverse;
    f->height = height;
    f->error = error;
    return true;
  }

  // Adds wrench p beyond facet `seed`: removes the facets that see p (connected, found by a
  // walk from the seed) and cones their horizon to p.
  bool AddPoint(int seed, int p, int iteration, ExpandingPolytopeStats* stats) {
    const Vector6 point = w_.col(p);
    // The buffers hold every live facet and each of its ridges, so that the walk appends
    // without a branch per neighbour (a slot is written, and counted only if it holds).
    const std::size_t bound = facets_.size() + 1;
    if (visible_.size() < bound) visible_.resize(2 * bound);
    if (horizon_.size() < 6 * bound) horizon_.resize(12 * bound);
    int* visible = visible_.data();
    std::pair<int, int>* horizon = horizon_.data();
    std::size_t num_visible = 0;
    std::size_t num_horizon = 0;
    facets_[seed].visit = iteration;
    facets_[seed].visible = true;
    facets_[seed].distance = facets_[seed].normal.dot(point) - facets_[seed].offset;
    visible[num_visible++] = seed;
    for (std::size_t k = 0; k < num_visible; ++k) {
      const int g = visible[k];
      for (int s = 0; s < 6; ++s) {
        const int h = facets_[g].neighbour[s];
        Facet& other = facets_[h];
        // A facet met again gets the same distance (same point, same hyperplane).
        const bool first = other.visit != iteration;
        other.visit = iteration;
        const double distance = other.normal.dot(point) - other.offset;
        other.distance = distance;
        const bool sees = distance > visible_tol_;
        other.visible = sees;
        visible[num_visible] = h;
        num_visible += first & sees;
        horizon[num_horizon] = {g, s};
        num_horizon += !sees;
      }
    }
    Mark(p);
    const int first_new = static_cast<int>(facets_.size());
    const int count = static_cast<int>(num_horizon);
    facets_.resize(facets_.size() + num_horizon);
    Facet* facets = facets_.data();
    // One new facet per horizon ridge (g, s): g's vertices with p in slot s, across slot s
    // the neighbour of g that does not see p. Slot s of g (removed below) is pointed at the
    // new facet, for the walks that follow.
    for (int k = 0; k < count; ++k) {
      const auto [g, s] = horizon[k];
      const int id = first_new + k;
      Facet& f = facets[id];
      Facet& old = facets[g];
      f.vertex = old.vertex;
      f.vertex[s] = p;
      const int outside = old.neighbour[s];
      const int outside_slot = old.back[s];
      f.neighbour[s] = outside;
      f.back[s] = static_cast<std::int8_t>(outside_slot);
      if (!HyperplaneThroughRidge(old, facets[outside], &f)) {
        ++stats->normals_orthogonalised;
        if (!Hyperplane(&f)) return Fail(stats, "degenerate facet");
      }
      Facet& o = facets[outside];
      o.neighbour[outside_slot] = id;
      o.back[outside_slot] = static_cast<std::int8_t>(s);
      old.neighbour[s] = id;
    }
    // The other ridges of a new facet f (on horizon ridge (g, s)) contain p. The one without
    // slot t is p and the face R of g without slots s and t (four vertices); the facets
    // around R form a cycle, and its arc that sees p runs from g to the first facet c whose
    // ridge across some slot is on the horizon: the new facet there is f's neighbour. The
    // walk leaves each facet across the slot of the vertex it entered with, and enters the
    // next at the slot of its vertex not in the shared ridge (the back pointer).
    const int max_steps = static_cast<int>(num_visible);
    for (int k = 0; k < count; ++k) {
      const int id = first_new + k;
      const int s = horizon[k].second;
      // The slots still unpaired (not s: its neighbour is the outside facet), as bits; only
      // this facet's own walks change them below, so the mask is read once.
      unsigned open = 0;
      for (int t = 0; t < 6; ++t) open |= unsigned{facets[id].neighbour[t] < 0} << t;
      for (; open != 0; open &= open - 1) {
        const int t = __builtin_ctz(open);
        int c = horizon[k].first;
        int leave = t;  // leave c across this slot ...
        int keep = s;   // ... through the ridge that holds c.vertex[keep]
        for (int step = 0;; ++step) {
          if (step > max_steps) return Fail(stats, "ridge walk does not close");
          const Facet& from = facets[c];
          const int next = from.neighbour[leave];
          if (next >= first_new) {
            // The new facet on horizon ridge (c, leave): c's vertices with p in slot leave,
            // so the vertex of it that f lacks, c.vertex[keep], is in slot keep.
            Facet& partner = facets[next];
            if (next == id || partner.neighbour[keep] >= 0) {
              return Fail(stats, "ridge in three facets");
            }
            facets[id].neighbour[t] = next;
            facets[id].back[t] = static_cast<std::int8_t>(keep);
            partner.neighbour[keep] = id;
            partner.back[keep] = static_cast<std::int8_t>(t);
            break;
          }
          const Facet& to = facets[next];
          if (to.visit != iteration || !to.visible) return Fail(stats, "ridge walk left the cap");
          const int kept = from.vertex[keep];
          const int entered = from.back[leave];
          // The slot of `kept` in `to`, without a branch per vertex.
          const int slot = (to.vertex[1] == kept) + 2 * (to.vertex[2] == kept) +
                           3 * (to.vertex[3] == kept) + 4 * (to.vertex[4] == kept) +
                           5 * (to.vertex[5] == kept);
          if (to.vertex[slot] != kept) return Fail(stats, "ridge walk lost its face");
          c = next;
          leave = slot;
          keep = entered;
        }
      }
    }
    for (std::size_t k = 0; k < num_visible; ++k) facets_[visible[k]].alive = false;
    for (int id = first_new; id < static_cast<int>(facets_.size()); ++id) {
      Push(id);
    }
    return true;
  }

  // The lower bound epsilon(W) >= b - e, for b the least offset of the live facets (> 0,
  // checked by the caller) and e = 1e-12 s. The live facets form a closed surface S (the
  // back pointers agree at every ridge) whose vertices are wrenches, and:
  // - S encloses the interior point z an odd number of times (mod 2): the boundary of the
  //   initial simplex does, and each insertion of p adds to S, mod 2, the boundary of the
  //   simplices co(f, p) over the removed facets f, none of which holds z (z is beneath the
  //   hyperplane of f, p beyond it), so the count at z does not change;
  // - 0 and z are on the same side (beneath) of every facet's hyperplane (offset > 0 and
  //   height > 0, measured here), so the segment from z to 0 meets no facet, and S
  //   encloses 0 as it encloses z;
  // - every vertex of a facet lies on its hyperplane to e (measured here), so S misses
  //   the open ball B(0, b - e), which is then enclosed by S with 0;
  // - what S encloses lies in co(W): from a point outside co(W) a ray leaves co(W) behind,
  //   and with it S.
  // Convexity of the polytope is not needed.
  bool Encloses() const {
    const double on_tol = kOnHyperplaneTolerance * scale_;
    const int count = static_cast<int>(facets_.size());
    for (int id = 0; id < count; ++id) {
      const Facet& f = facets_[id];
      if (!f.alive) continue;
      for (int s = 0; s < 6; ++s) {
        if (std::abs(f.normal.dot(w_.col(f.vertex[s])) - f.offset) > on_tol) return false;
      }
      if (!(f.offset - f.normal.dot(interior_) > on_tol)) return false;
      for (int s = 0; s < 6; ++s) {
        const Facet& g = facets_[f.neighbour[s]];
        const int back = f.back[s];
        if (!g.alive || back < 0 || back >= 6 || g.neighbour[back] != id) return false;
      }
    }
    return true;
  }

  const WrenchMatrix& w_;
  const double scale_;
  const double visible_tol_;
  const double queue_margin_ = kCertificateTolerance * scale_;
  double bound_ = std::numeric_limits<double>::infinity();     // least h_W(n) seen
  double unqueued_ = std::numeric_limits<double>::infinity();  // least offset not queued
  Vector6 interior_;
  std::vector<Facet>& facets_;
  std::vector<bool> in_polytope_;
  std::vector<int> vertices_;
  std::vector<int>& visible_;
  std::vector<std::pair<int, int>>& horizon_;
  std::vector<QueueEntry>& queue_;
};

}  // namespace

bool EpsilonByExpandingPolytope(const WrenchMatrix& wrenches, EpsilonResult* result,
                                ExpandingPolytopeStats* stats) {
  ExpandingPolytopeStats local;
  if (stats == nullptr) stats = &local;
  *stats = ExpandingPolytopeStats{};
  *result = EpsilonResult{};
  if (wrenches.cols() < 7) return true;
  if (wrenches.cols() > std::numeric_limits<int>::max()) {
    stats->failure = "more columns than an int counts";
    return false;
  }
  const double scale = wrenches.colwise().norm().maxCoeff();
  if (!(scale > 0.0)) return true;
  ExpandingPolytope polytope(wrenches, scale, &ThreadWorkspace());
  if (!polytope.BuildSimplex(stats)) {
    if (stats->flat) return true;  // W within a slab of half-width tol: not force closure
    stats->failure = "degenerate simplex";
    return false;
  }
  const bool certified = polytope.Expand(result, stats);
  polytope.CollectVertices(stats);
  if (!certified) *result = EpsilonResult{};
  return certified;
}

}  // namespace internal
}  // namespace cograsp
