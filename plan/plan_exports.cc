#include "plan_exports.h"

#include "cograsp/figures/trial_figures.h"
#include "cograsp/plot/plot.h"

namespace cograsp {

void WriteHeatmap(const TrialSession& trial, const QualityMatrix& qt, const std::string& path) {
  HeatmapSpec spec = HeatmapSpecFromMatrix(qt, trial, "GO optimum");
  const auto& agents = trial.spec().agents;
  spec.title = trial.spec().id + ": joint quality " + trial.metric().name() + " (true hands)";
  spec.x_label = "agent " + agents[1].id + " hypothesis j";
  spec.y_label = "agent " + agents[0].id + " hypothesis i";
  WriteQualityHeatmap(path, spec);
}

}  // namespace cograsp
