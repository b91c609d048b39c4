#pragma once
// The Fig. 5 heatmap of an in-process trial as cograsp-plan titles it.

#include <string>

#include "cograsp/planning/trial_session.h"
#include "cograsp/planning/matrices.h"

namespace cograsp {

/// heatmap_QT.png: QT coloured by status and quality, GO and the choice marked,
/// axes named after the first two agents.
void WriteHeatmap(const TrialSession& trial, const QualityMatrix& qt, const std::string& path);

}  // namespace cograsp
