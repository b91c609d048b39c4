#include "grasp_report.h"

#include "cograsp/model/pose.h"
#include "cograsp/quality/report.h"

namespace cograsp {

namespace {

// Adding 0.0 turns -0.0 into 0.0 for tidier output.
nlohmann::json Vector(const Eigen::Vector3d& v) { return {v.x() + 0.0, v.y() + 0.0, v.z() + 0.0}; }

// The quality block: EvaluateGrasp when there are contacts; with none, the grasp is
// not force closure and the signed quality is undefined (null).
nlohmann::json QualityJson(const GraspResult& grasp, const Object& object,
                           const std::vector<Task>& tasks) {
  if (!grasp.contacts.empty()) {
    const WrenchMatrix W = PrimitiveWrenches(grasp.Contacts(), object.frame());
    return ToJson(EvaluateGrasp(W, tasks));
  }
  nlohmann::json json = {{"force_closure", false}, {"epsilon", 0.0}};
  json["tasks"] = nlohmann::json::object();
  for (const Task& task : tasks) json["tasks"][task.name] = {{"rho", 0.0}, {"signed", nullptr}};
  return json;
}

}  // namespace

nlohmann::json GraspJson(const GraspResult& grasp, const Hand& hand, const Object& object,
                         const std::vector<Task>& tasks) {
  nlohmann::json json;
  json["status"] = ToString(grasp.status);
  json["joints"] = nlohmann::json::object();
  for (size_t j = 0; j < hand.joints().size(); ++j) {
    json["joints"][hand.joints()[j].name] = grasp.state.joints[j];
  }
  const Eigen::Vector4d q = QuaternionWxyz(grasp.state.X_OP);
  json["palm_pose"] = {{"position", Vector(grasp.state.X_OP.translation())},
                       {"orientation", {q[0], q[1], q[2], q[3]}}};
  json["contacts"] = nlohmann::json::array();
  for (const HandContact& c : grasp.contacts) {
    json["contacts"].push_back({{"link", c.link},
                                {"position", Vector(c.contact.position)},
                                {"normal", Vector(c.contact.normal)}});
  }
  json["quality"] = QualityJson(grasp, object, tasks);
  return json;
}

}  // namespace cograsp
