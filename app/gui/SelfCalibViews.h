#pragma once
// What the self-calibration page shows of one outcome, as plain values for its views: the
// result HTML (frame-explicit names, units), the 3D snapshot (robot poses, the cameras
// through the recovered X, the reconstructed points) and the per-image residual chart.

#include "widgets/ChartSpec.h"
#include "widgets/SceneSnapshot.h"

#include <QString>

namespace hew::gui {

struct SelfCalibOutcome;

QString selfCalibHtml(const SelfCalibOutcome& o);
widgets::SceneSnapshot selfCalibSnapshot(const SelfCalibOutcome& o);
widgets::ChartSpec selfCalibResidualChart(const SelfCalibOutcome& o);

}  // namespace hew::gui
