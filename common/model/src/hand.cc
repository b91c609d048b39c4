#include "cograsp/model/hand.h"

#include <algorithm>
#include <stdexcept>

namespace cograsp {

using Eigen::Isometry3d;

int Hand::FindLink(const std::string& name) const {
  for (size_t i = 0; i < links_.size(); ++i) {
    if (links_[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

int Hand::FindJoint(const std::string& name) const {
  for (size_t i = 0; i < joints_.size(); ++i) {
    if (joints_[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

int Hand::FindDof(const std::string& name) const {
  for (size_t i = 0; i < dofs_.size(); ++i) {
    if (dofs_[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

Eigen::VectorXd Hand::JointsFromDofs(const Eigen::VectorXd& dof_values) const {
  Eigen::VectorXd q(joints_.size());
  for (size_t j = 0; j < joints_.size(); ++j) {
    const HandJoint& joint = joints_[j];
    const double value = joint.dof >= 0 ? joint.offset + joint.ratio * dof_values[joint.dof] : 0.0;
    q[j] = std::clamp(value, joint.lower, joint.upper);
  }
  return q;
}

Eigen::VectorXd Hand::PreshapeDofs(const std::string& preshape) const {
  Eigen::VectorXd values(dofs_.size());
  for (size_t d = 0; d < dofs_.size(); ++d) values[d] = dofs_[d].open;
  if (preshape.empty() || (preshape == "open" && !preshapes_.count("open"))) return values;
  const auto it = preshapes_.find(preshape);
  if (it == preshapes_.end()) {
    throw std::out_of_range("hand " + name_ + ": preshape: no preshape '" + preshape + "'");
  }
  for (const auto& [dof, value] : it->second) values[FindDof(dof)] = value;
  return values;
}

Eigen::VectorXd Hand::DofsFromJoints(const Eigen::VectorXd& joints) const {
  Eigen::VectorXd values(dofs_.size());
  for (size_t d = 0; d < dofs_.size(); ++d) values[d] = joints[dofs_[d].driver];
  return values;
}

HandState Hand::MakeState(const Eigen::Isometry3d& X_OP, const std::string& preshape) const {
  HandState state;
  state.X_OP = X_OP;
  state.joints = JointsFromDofs(PreshapeDofs(preshape));
  return state;
}

std::vector<Eigen::Isometry3d> Hand::LinkPosesInRoot(const Eigen::VectorXd& joints) const {
  std::vector<Isometry3d> X_HL(links_.size());
  for (size_t l = 0; l < links_.size(); ++l) {
    const HandLink& link = links_[l];
    Isometry3d X = link.parent >= 0 ? X_HL[link.parent] * link.X_PJ : link.X_PJ;
    if (link.joint >= 0) {
      const HandJoint& joint = joints_[link.joint];
      const double q = joints[link.joint];
      if (joint.type == HandJoint::Type::kPrismatic) {
        X.translate(q * joint.axis);
      } else {
        X.rotate(Eigen::AngleAxisd(q, joint.axis));
      }
    }
    X_HL[l] = X;
  }
  return X_HL;
}

std::vector<Eigen::Isometry3d> Hand::LinkPoses(const HandState& state) const {
  std::vector<Isometry3d> X = LinkPosesInRoot(state.joints);
  const Isometry3d X_HP = X[palm_link_] * X_LP_;
  const Isometry3d X_OH = state.X_OP * X_HP.inverse();
  for (Isometry3d& X_L : X) X_L = X_OH * X_L;
  return X;
}

double Hand::LeverArm(int joint, int link) const { return lever_(joint, link); }

}  // namespace cograsp
