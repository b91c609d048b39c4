// Primitive-based pre-planner (Miller et al. 2003; DESIGN §5.3): approaches on
// a grid over each face of each box, radially and along the axis of each
// cylinder, from many directions at each sphere.
#include <cmath>
#include <random>

#include "preplanners.h"

namespace cograsp {
namespace {

// Points per face axis of extent @p dim: 2 floor(dim / 0.1 m) + 1 at density 1,
// spread evenly inside the face (never on its edges): offsets (k + 1 + shift) / (n + 1)
// - 1/2 of dim, with @p shift in [-1/2, 1/2] (0 without jitter): a shifted grid stays
// at least half a spacing inside the face.
std::vector<double> GridOffsets(double dim, double density, double shift = 0.0) {
  const int n = Scaled(2 * static_cast<int>(std::floor(dim / 0.1)) + 1, density);
  std::vector<double> offsets;
  for (int k = 0; k < n; ++k) offsets.push_back(((k + 1.0 + shift) / (n + 1.0) - 0.5) * dim);
  return offsets;
}

// The seeded part of the primitive planner: uniform draws in [lo, hi) when the spec
// jitters, else @p fixed (and no draw).
class Jitter {
 public:
  Jitter(bool on, std::mt19937_64* rng) : on_(on && rng != nullptr), rng_(rng) {}
  double Draw(double lo, double hi, double fixed) {
    if (!on_) return fixed;
    return std::uniform_real_distribution<double>(lo, hi)(*rng_);
  }

 private:
  bool on_;
  std::mt19937_64* rng_;
};

class PrimitivePlanner final : public PrePlanner {
 public:
  explicit PrimitivePlanner(const PreplannerSpec& spec) : spec_(spec) {}
  std::string name() const override { return "primitive"; }
  std::string signature() const override { return "primitive/v2" + SamplingSignature(spec_); }
  bool uses_seed() const override { return spec_.jitter; }
  const std::vector<double>& standoffs() const override { return spec_.standoffs; }

  std::vector<ApproachCandidate> Propose(const Object& object, const Hand& hand,
                                         std::mt19937_64* rng) const override {
    ApproachSampler s(hand, object, spec_);
    Jitter jitter(spec_.jitter, rng);
    for (const Primitive& p : object.primitives()) {
      switch (p.shape) {
        case Primitive::Shape::kBox:
          ProposeBox(p, spec_.density, &jitter, &s);
          break;
        case Primitive::Shape::kCylinder:
          ProposeCylinder(p, spec_.density, &jitter, &s);
          break;
        case Primitive::Shape::kSphere:
          ProposeSphere(p, &jitter, &s);
          break;
      }
    }
    return s.Take();
  }

 private:
  // Each face: a grid of approach points, approach along the inward normal,
  // thumb along both face axes and their negatives. Jitter: one shift of the grid
  // per face axis, drawn face by face (axis x, y, z; side +, -).
  static void ProposeBox(const Primitive& p, double density, Jitter* jitter, ApproachSampler* s) {
    const Eigen::Matrix3d R = p.X_OS.rotation();
    for (int axis = 0; axis < 3; ++axis) {
      const int a = (axis + 1) % 3, b = (axis + 2) % 3;
      for (double side : {1.0, -1.0}) {
        const Eigen::Vector3d n_out = side * R.col(axis);
        const Eigen::Vector3d face = p.X_OS.translation() + n_out * (0.5 * p.size[axis]);
        const double shift_a = jitter->Draw(-0.5, 0.5, 0.0);
        const double shift_b = jitter->Draw(-0.5, 0.5, 0.0);
        for (double u : GridOffsets(p.size[a], density, shift_a)) {
          for (double v : GridOffsets(p.size[b], density, shift_b)) {
            const Eigen::Vector3d target = face + u * R.col(a) + v * R.col(b);
            for (int t : {a, b}) {
              for (double sign : {1.0, -1.0}) {
                s->Add(target, -n_out, sign * R.col(t), p.size[t]);
              }
            }
          }
        }
      }
    }
  }

  // Radially at 8 angles (at density 1) on a grid along the axis, thumb along the
  // axis or around it; and along the axis onto both caps. Jitter: a phase of the
  // angles (within one step) and a shift of the axis grid.
  static void ProposeCylinder(const Primitive& p, double density, Jitter* jitter,
                              ApproachSampler* s) {
    const Eigen::Matrix3d R = p.X_OS.rotation();
    const Eigen::Vector3d z = R.col(2), x = R.col(0), y = R.col(1);
    const int angles = Scaled(8, density);
    const double phase = jitter->Draw(0.0, 1.0, 0.0);
    const double shift = jitter->Draw(-0.5, 0.5, 0.0);
    for (int k = 0; k < angles; ++k) {
      const double th = 2.0 * M_PI * (k + phase) / angles;
      const Eigen::Vector3d radial = std::cos(th) * x + std::sin(th) * y;
      const Eigen::Vector3d tangent = z.cross(radial);
      for (double w : GridOffsets(p.length, density, shift)) {
        const Eigen::Vector3d target = p.X_OS.translation() + w * z + p.radius * radial;
        for (double sign : {1.0, -1.0}) {
          s->Add(target, -radial, sign * z, p.length);
          s->Add(target, -radial, sign * tangent, 2.0 * p.radius);
        }
      }
    }
    for (double side : {1.0, -1.0}) {
      const Eigen::Vector3d target = p.X_OS.translation() + side * 0.5 * p.length * z;
      for (int k = 0; k < 4; ++k) {
        const double th = 2.0 * M_PI * k / 4.0;
        s->Add(target, -side * z, std::cos(th) * x + std::sin(th) * y, 2.0 * p.radius);
      }
    }
  }

  // From the 6 axis and 8 diagonal directions, 4 thumb rolls each. Jitter: the
  // whole set turned about the primitive's z axis by a uniform angle.
  static void ProposeSphere(const Primitive& p, Jitter* jitter, ApproachSampler* s) {
    const double turn = jitter->Draw(0.0, 2.0 * M_PI, 0.0);
    const Eigen::Matrix3d R =
        p.X_OS.rotation() * Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    std::vector<Eigen::Vector3d> dirs;
    for (int a = 0; a < 3; ++a) {
      dirs.push_back(R.col(a));
      dirs.push_back(-R.col(a));
    }
    for (double i : {1.0, -1.0}) {
      for (double j : {1.0, -1.0}) {
        for (double k : {1.0, -1.0}) dirs.push_back((R * Eigen::Vector3d(i, j, k)).normalized());
      }
    }
    for (const Eigen::Vector3d& d : dirs) {
      const Eigen::Vector3d ref =
          std::abs(d.dot(R.col(0))) < 0.9 ? R.col(0) : Eigen::Vector3d(R.col(1));
      const Eigen::Vector3d t1 = (ref - ref.dot(d) * d).normalized();
      const Eigen::Vector3d t2 = d.cross(t1);
      const Eigen::Vector3d target = p.X_OS.translation() + p.radius * d;
      for (const Eigen::Vector3d& t : {t1, t2, Eigen::Vector3d(-t1), Eigen::Vector3d(-t2)}) {
        s->Add(target, -d, t, 2.0 * p.radius);
      }
    }
  }

  PreplannerSpec spec_;
};

}  // namespace

std::unique_ptr<PrePlanner> MakePrimitivePlanner(const PreplannerSpec& spec) {
  return std::make_unique<PrimitivePlanner>(spec);
}

}  // namespace cograsp
