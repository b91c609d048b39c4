#include "cograsp/quality/report.h"

#include <chrono>

namespace cograsp {

QualityReport EvaluateGrasp(const WrenchMatrix& wrenches, const std::vector<Task>& tasks,
                            EvaluationTiming* timing) {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point start = Clock::now();
  QualityReport report;
  report.epsilon = ComputeEpsilon(wrenches);
  const Clock::time_point epsilon_done = Clock::now();
  const std::vector<double> rho = report.epsilon.force_closure
                                      ? TaskRhoLp(wrenches, tasks)
                                      : std::vector<double>(tasks.size(), 0.0);
  for (std::size_t t = 0; t < tasks.size(); ++t) {
    // Force closure by the hull decides; rho = 0 there only at the tolerance edge.
    TaskQuality quality;
    quality.rho = rho[t];
    quality.signed_quality =
        rho[t] > 0.0 ? rho[t] : -TaskDistancePlus(wrenches, tasks[t]);
    report.tasks.emplace_back(tasks[t].name, quality);
  }
  if (timing != nullptr) {
    const Clock::time_point end = Clock::now();
    timing->epsilon_s = std::chrono::duration<double>(epsilon_done - start).count();
    timing->tasks_s = std::chrono::duration<double>(end - epsilon_done).count();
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
