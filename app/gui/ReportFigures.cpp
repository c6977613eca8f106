#include "gui/ReportFigures.h"

#include "widgets/OffscreenRenderer.h"
#include "widgets/SnapshotFactory.h"

#include <QDir>

namespace hew::gui {

cli::FigureOutcome writeReportFigures(const cli::FigureRequest& r) {
  cli::FigureOutcome out;
  if (r.session == nullptr || r.result == nullptr) return out;
  widgets::SnapshotInput in;
  in.session = r.session;
  in.sessionDir = r.sessionDir;
  in.result = r.result;
  const widgets::SceneSnapshot snap = widgets::makeSnapshot(in);
  widgets::quietVtkOutput();
  std::string why;
  auto renderer = widgets::OffscreenRenderer::create(&why);
  if (!renderer) {
    out.warnings.push_back("no figures (software rendering unavailable: " + why + ")");
    return out;
  }
  out.glRenderer = renderer->rendererDescription();
  const QDir dir(QString::fromStdString(r.dir));
  auto save = [&](const Expected<QImage>& image, const char* name) {
    if (!image) {
      out.warnings.push_back(std::string("figure ") + name + ": " + image.status().message());
      return;
    }
    if (!image->save(dir.filePath(name))) {
      out.warnings.push_back("cannot write " + dir.filePath(name).toStdString() +
                             ": check the folder is writable");
      return;
    }
    out.written.emplace_back(name);
  };
  save(renderer->renderScene(snap, r.width, r.height), "scene.png");
  save(renderer->renderPlot(widgets::PlotKind::SampleResiduals, snap, r.width, r.height),
       "residuals.png");
  save(renderer->renderPlot(widgets::PlotKind::InvariantMismatch, snap, r.width, r.height),
       "invariants.png");
  save(renderer->renderPlot(widgets::PlotKind::SolverComparison, snap, r.width, r.height / 2),
       "solvers.png");
  bool hasImages = false;
  for (const auto& s : snap.samples) hasImages |= !s.detectedCorners.empty() && !s.cornersFromPose;
  if (hasImages)
    save(renderer->renderPlot(widgets::PlotKind::Reprojection, snap, r.width, r.height / 2),
         "reprojection.png");
  return out;
}

}  // namespace hew::gui
