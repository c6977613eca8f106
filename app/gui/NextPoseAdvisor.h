#pragma once
// The input of the one next-pose advisor (core/acquisition/NextPoseAdvisor.h, which
// documents the method) for the GUI's panels, taken from the document and its snapshot:
// the used samples, the session's camera model with its distortion, the target layout's
// points, and the recommended eye-in-hand result with its 1σ.

#include "acquisition/NextPoseAdvisor.h"
#include "gui/SessionDocument.h"
#include "widgets/SceneSnapshot.h"

namespace hew::gui {

using AdvisorLimits = acquisition::AdvisorLimits;
using PoseSuggestion = acquisition::PoseSuggestion;
using CoverageReport = acquisition::CoverageReport;
using AdvisorInput = acquisition::AdvisorInput;

AdvisorInput advisorInput(const SessionDocument& doc, const widgets::SceneSnapshot& snapshot,
                          const AdvisorLimits& limits);

}  // namespace hew::gui
