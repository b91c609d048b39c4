#include "plan_exports.h"

#include "cograsp/model/scene_export.h"
#include "cograsp/plot/plot.h"

namespace cograsp {
namespace {

CellStatus ToCell(JointStatus s) {
  switch (s) {
    case JointStatus::kOk:
      return CellStatus::kOk;
    case JointStatus::kCollision:
      return CellStatus::kCollision;
    case JointStatus::kNotClosure:
      break;
  }
  return CellStatus::kNotForceClosure;
}

}  // namespace

void WriteHeatmap(const InProcessTrial& trial, const QualityMatrix& qt, const std::string& path) {
  HeatmapSpec spec;
  spec.Resize(qt.rows, qt.cols);
  for (int i = 0; i < qt.rows; ++i) {
    for (int j = 0; j < qt.cols; ++j) {
      spec.cell(i, j).status = ToCell(qt.at(i, j).status);
      spec.cell(i, j).value = qt.at(i, j).rho;
    }
  }
  const auto& agents = trial.spec().agents;
  spec.title = trial.spec().id + ": joint quality " + trial.metric().name() + " (true hands)";
  spec.x_label = "agent " + agents[1].id + " hypothesis j";
  spec.y_label = "agent " + agents[0].id + " hypothesis i";
  spec.colorbar_label = trial.metric().is_epsilon() ? "epsilon" : "rho " + trial.metric().name();
  const RefereeVerdict& v = trial.verdict();
  HeatmapMarker go;
  go.row = v.go.tuple[0];
  go.col = v.go.tuple[1];
  go.shape = MarkerShape::kRing;
  go.label = "GO optimum";
  HeatmapMarker chosen;
  chosen.row = trial.choices()[0];
  chosen.col = trial.choices()[1];
  chosen.shape = MarkerShape::kCross;
  chosen.color = Rgb{20, 120, 255};
  chosen.label = std::string(ToString(trial.spec().method)) + " choice";
  spec.markers = {go, chosen};
  WriteQualityHeatmap(path, spec);
}

void WriteScene(const InProcessTrial& trial, const std::string& path) {
  static const Eigen::Vector4d kChosen[] = {{0.15, 0.35, 0.9, 1.0}, {0.1, 0.7, 0.3, 1.0},
                                            {0.6, 0.2, 0.8, 1.0}, {0.9, 0.8, 0.1, 1.0}};
  const auto sets = trial.hypothesis_sets();
  const auto& agents = trial.spec().agents;
  std::vector<SceneHand> hands;
  for (std::size_t k = 0; k < sets.size(); ++k) {
    SceneHand chosen;
    chosen.hand = sets[k]->hand;
    chosen.state = sets[k]->items[static_cast<std::size_t>(trial.choices()[k])].state;
    chosen.rgba = kChosen[k % 4];
    chosen.name = agents[k].id + "_chosen";
    hands.push_back(chosen);
    SceneHand go = chosen;
    go.state = sets[k]->items[static_cast<std::size_t>(trial.verdict().go.tuple[k])].state;
    go.rgba = Eigen::Vector4d(1.0, 0.55, 0.1, 0.45);
    go.name = agents[k].id + "_go";
    hands.push_back(go);
  }
  ExportSceneGlb(path, trial.object(), hands);
}

}  // namespace cograsp
