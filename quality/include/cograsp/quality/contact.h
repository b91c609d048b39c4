#pragma once
/// @file Point contacts with Coulomb friction and their primitive wrenches (DESIGN §4.1).

#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace cograsp {

/// A 6 x n matrix whose columns are wrenches [f; tau / R_max].
using WrenchMatrix = Eigen::Matrix<double, 6, Eigen::Dynamic>;

/// One hard-finger point contact on the object, in the object frame.
struct Contact {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< p_i, metres.
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();   ///< n_i, unit, pointing INTO the object.
  double friction = 0.5;                               ///< Coulomb coefficient mu.
  int cone_edges = 8;                                  ///< m, edges of the linearised cone.
  std::optional<Eigen::Vector3d> tangent;              ///< t1 if given; else DESIGN §4.1 rule.
};

/// The frame in which torques are taken and scaled: centre c and R_max.
struct WrenchFrame {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  ///< c, the object's volume centroid.
  double max_radius = 1.0;                           ///< R_max > 0, metres.
};

/// The tangent t1 of DESIGN §4.1 for inward unit normal @p n
/// (a = e_x if |n_x| < 0.9 else e_y; t1 = normalize(a - (a.n) n)).
Eigen::Vector3d DefaultTangent(const Eigen::Vector3d& n);

/// Primitive wrenches of one contact: cone_edges columns,
/// f_k = n + mu (cos th_k t1 + sin th_k t2), w_k = [f_k; (p - c) x f_k / R_max].
/// @pre normal is unit length; cone_edges >= 1; frame.max_radius > 0.
WrenchMatrix PrimitiveWrenches(const Contact& contact, const WrenchFrame& frame);

/// Primitive wrenches of all contacts, concatenated column-wise in contact order.
WrenchMatrix PrimitiveWrenches(const std::vector<Contact>& contacts, const WrenchFrame& frame);

/// The wrench set of several hands united: columns of @p a followed by those of @p b.
WrenchMatrix UniteWrenches(const WrenchMatrix& a, const WrenchMatrix& b);

}  // namespace cograsp
