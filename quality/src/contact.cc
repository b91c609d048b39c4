#include "cograsp/quality/contact.h"

#include <cmath>

#include <Eigen/Geometry>

namespace cograsp {

Eigen::Vector3d DefaultTangent(const Eigen::Vector3d& n) {
  const Eigen::Vector3d a =
      std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  return (a - a.dot(n) * n).normalized();
}

namespace {

// t1 of the contact: the given tangent projected onto the tangent plane, or
// the DESIGN §4.1 default.
Eigen::Vector3d ContactTangent(const Contact& contact) {
  const Eigen::Vector3d& n = contact.normal;
  if (contact.tangent) {
    const Eigen::Vector3d t = *contact.tangent - contact.tangent->dot(n) * n;
    if (t.norm() > 1e-12) return t.normalized();
  }
  return DefaultTangent(n);
}

}  // namespace

WrenchMatrix PrimitiveWrenches(const Contact& contact, const WrenchFrame& frame) {
  const Eigen::Vector3d& n = contact.normal;
  const Eigen::Vector3d t1 = ContactTangent(contact);
  const Eigen::Vector3d t2 = n.cross(t1);
  const Eigen::Vector3d r = contact.position - frame.center;
  const int m = contact.cone_edges;
  WrenchMatrix wrenches(6, m);
  for (int k = 0; k < m; ++k) {
    const double theta = 2.0 * M_PI * k / m;
    const Eigen::Vector3d f =
        n + contact.friction * (std::cos(theta) * t1 + std::sin(theta) * t2);
    wrenches.col(k).head<3>() = f;
    wrenches.col(k).tail<3>() = r.cross(f) / frame.max_radius;
  }
  return wrenches;
}

WrenchMatrix PrimitiveWrenches(const std::vector<Contact>& contacts, const WrenchFrame& frame) {
  int total = 0;
  for (const Contact& c : contacts) total += c.cone_edges;
  WrenchMatrix wrenches(6, total);
  int column = 0;
  for (const Contact& c : contacts) {
    wrenches.middleCols(column, c.cone_edges) = PrimitiveWrenches(c, frame);
    column += c.cone_edges;
  }
  return wrenches;
}

WrenchMatrix UniteWrenches(const WrenchMatrix& a, const WrenchMatrix& b) {
  WrenchMatrix united(6, a.cols() + b.cols());
  united << a, b;
  return united;
}

}  // namespace cograsp
