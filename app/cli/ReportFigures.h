#pragma once
// The figures of `report` (the 3D scene and the plots, rendered headless by widgets/ through
// EGL) are optional: a build without Qt and VTK (-DHEW_BUILD_GUI=OFF) writes the same
// verdict, result.json and report.html without them. The GUI build installs its renderer
// here before the commands run (app/main.cpp).

#include "session/CalibrationResult.h"
#include "session/Session.h"

#include <functional>
#include <string>
#include <vector>

namespace hew::cli {

struct FigureRequest {
  const session::Session* session = nullptr;
  std::string sessionDir;
  const session::CalibrationResult* result = nullptr;
  std::string dir;  // the report folder
  int width = 1280, height = 800;
};

struct FigureOutcome {
  std::vector<std::string> written;   // file names in dir
  std::vector<std::string> warnings;  // "no figures: ..." and the like
  std::string glRenderer;             // what drew them ("llvmpipe (...) via EGL surfaceless")
};

using FigureRenderer = std::function<FigureOutcome(const FigureRequest&)>;

void setFigureRenderer(FigureRenderer renderer);
const FigureRenderer& figureRenderer();  // empty in a build without the GUI

}  // namespace hew::cli
