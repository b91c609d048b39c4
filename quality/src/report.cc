#include "cograsp/quality/report.h"

namespace cograsp {

QualityReport EvaluateGrasp(const WrenchMatrix& wrenches, const std::vector<Task>& tasks) {
  QualityReport report;
  report.epsilon = ComputeEpsilon(wrenches);
  for (const Task& task : tasks) {
    TaskQuality quality;
    if (report.epsilon.force_closure) {
      quality = EvaluateTask(wrenches, task);
    } else {
      quality.rho = 0.0;
      quality.signed_quality = -TaskDistancePlus(wrenches, task);
    }
    report.tasks.emplace_back(task.name, quality);
  }
  return report;
}

nlohmann::json ToJson(const QualityReport& report) {
  nlohmann::json json;
  json["force_closure"] = report.epsilon.force_closure;
  json["epsilon"] = report.epsilon.epsilon;
  json["tasks"] = nlohmann::json::object();
  for (const auto& [name, quality] : report.tasks) {
    json["tasks"][name] = {{"rho", quality.rho}, {"signed", quality.signed_quality}};
  }
  return json;
}

}  // namespace cograsp
