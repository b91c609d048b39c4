#pragma once
/// @file Pictures of one in-process trial that has run: the Fig. 5 heatmap of its
/// joint-quality matrix QT and its .glb scene. cograsp-plan and the experiment
/// report draw them the same way; each sets its own titles.

#include <string>

#include "cograsp/planning/trial_session.h"
#include "cograsp/planning/matrices.h"
#include "cograsp/plot/plot.h"

namespace cograsp {

/// The heatmap of @p qt (rows: the first agent's hypotheses, columns: the
/// second's) for @p trial after Run: collision and not-force-closure cells by
/// status, ok cells by rho; colour-bar label "epsilon" (NTS) or "rho <task>";
/// a red ring on the GO pair labelled @p go_label and a blue cross on the pair
/// the trial chose, labelled "<method> choice". Title and axis labels are left
/// to the caller (the axis labels keep the plot library's defaults).
HeatmapSpec HeatmapSpecFromMatrix(const QualityMatrix& qt, const TrialSession& trial,
                                  const std::string& go_label);

/// Writes @p path (glTF binary): the object, every agent's hand at its chosen
/// grasp (blue, green, purple, yellow, …) named "<id>_chosen", and at its GO
/// grasp (translucent orange) named "<id>_go".
void WriteTrialScene(const TrialSession& trial, const std::string& path);

}  // namespace cograsp
