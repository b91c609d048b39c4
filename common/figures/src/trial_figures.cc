#include "cograsp/figures/trial_figures.h"

#include <vector>

#include <Eigen/Core>

#include "cograsp/model/scene_export.h"
#include "cograsp/planning/strategy.h"

namespace cograsp {
namespace {

CellStatus ToCell(JointStatus status) {
  switch (status) {
    case JointStatus::kOk:
      return CellStatus::kOk;
    case JointStatus::kCollision:
      return CellStatus::kCollision;
    case JointStatus::kNotClosure:
      break;
  }
  return CellStatus::kNotForceClosure;
}

HeatmapMarker Marker(int row, int col, MarkerShape shape, const std::string& label) {
  HeatmapMarker marker;
  marker.row = row;
  marker.col = col;
  marker.shape = shape;
  marker.label = label;
  return marker;
}

}  // namespace

HeatmapSpec HeatmapSpecFromMatrix(const QualityMatrix& qt, const TrialSession& trial,
                                  const std::string& go_label) {
  HeatmapSpec spec;
  spec.Resize(qt.rows, qt.cols);
  for (int i = 0; i < qt.rows; ++i) {
    for (int j = 0; j < qt.cols; ++j) {
      spec.cell(i, j).status = ToCell(qt.at(i, j).status);
      spec.cell(i, j).value = qt.at(i, j).rho;
    }
  }
  spec.colorbar_label = trial.metric().is_epsilon() ? "epsilon" : "rho " + trial.metric().name();
  const std::vector<int>& go = trial.verdict().go.tuple;
  const std::vector<int>& chosen = trial.choices();
  HeatmapMarker cross = Marker(chosen[0], chosen[1], MarkerShape::kCross,
                               std::string(ToString(trial.spec().method)) + " choice");
  cross.color = Rgb{20, 120, 255};
  spec.markers = {Marker(go[0], go[1], MarkerShape::kRing, go_label), cross};
  return spec;
}

void WriteTrialScene(const TrialSession& trial, const std::string& path) {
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
