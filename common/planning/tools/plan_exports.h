#pragma once
// Pictures of an in-process trial: the Fig. 5 heatmap of QT and the .glb scene.

#include <string>

#include "cograsp/planning/in_process_trial.h"
#include "cograsp/planning/matrices.h"

namespace cograsp {

/// heatmap_QT.png: QT coloured by status and quality, GO and the choice marked.
void WriteHeatmap(const InProcessTrial& trial, const QualityMatrix& qt, const std::string& path);

/// scene.glb: the object, every agent's hand at its chosen grasp (blue/green/…)
/// and at its GO grasp (translucent orange).
void WriteScene(const InProcessTrial& trial, const std::string& path);

}  // namespace cograsp
