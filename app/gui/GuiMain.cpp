#include "gui/GuiMain.h"

#include "gui/MainWindow.h"
#include "widgets/OffscreenRenderer.h"
#include "widgets/SceneView.h"

#include <QApplication>
#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QTimer>

#include <cstdlib>
#include <cstring>
#include <iostream>
#include <memory>

// The .qrc lives in the static library hew_gui: its initialiser must be referenced (by the
// window too, so that a window made without `gui`, as in the widget tests, has its icon).
void hewInitWorkbenchResources() { Q_INIT_RESOURCE(workbench); }
static void initWorkbenchResources() { hewInitWorkbenchResources(); }

namespace hew::gui {

namespace {

bool hasDisplay() {
  const char* platform = std::getenv("QT_QPA_PLATFORM");
  if (platform != nullptr && *platform != 0) return true;  // offscreen, vnc, ... chosen explicitly
  for (const char* v : {"DISPLAY", "WAYLAND_DISPLAY"}) {
    const char* d = std::getenv(v);
    if (d != nullptr && *d != 0) return true;
  }
  return false;
}

std::string findSampleSession(const char* argv0) {
  QStringList candidates;
  const QString exeDir = QFileInfo(QString::fromLocal8Bit(argv0)).absolutePath();
  candidates << exeDir + "/../share/handeye-workbench/projects/sample-eye-in-hand"
             << QString(HEW_INSTALLED_PROJECTS_DIR) + "/sample-eye-in-hand"
             << QString(HEW_PROJECTS_DIR) + "/sample-eye-in-hand";
  for (const auto& c : candidates)
    if (QFileInfo::exists(c + "/robot_poses.csv") || QFileInfo::exists(c + "/session.json"))
      return QDir(c).absolutePath().toStdString();
  return {};
}

bool looksLikeSession(const char* p) {
  const QFileInfo info(QString::fromLocal8Bit(p));
  if (info.isDir())
    return QFileInfo::exists(info.absoluteFilePath() + "/session.json") ||
           QFileInfo::exists(info.absoluteFilePath() + "/robot_poses.csv");
  return info.isFile() && info.suffix().compare("json", Qt::CaseInsensitive) == 0;
}

int runGui(const std::string& argv0, const std::string& session) {
  initWorkbenchResources();
  QApplication::setOrganizationName("HandEyeWorkbench");
  QApplication::setApplicationName("handeye-workbench");
  QApplication::setApplicationVersion("0.1.0");
  widgets::quietVtkOutput();
  int argc = 1;
  std::string name = argv0;
  char* argv[] = {name.data(), nullptr};
  QApplication app(argc, argv);
  QApplication::setWindowIcon(QIcon(":/hew/handeye-workbench.svg"));
  QApplication::setDesktopFileName("handeye-workbench");
  MainWindow window;
  window.show();
  if (!session.empty())
    window.openPath(QString::fromStdString(session));
  else
    window.offerRecovery();  // a new session that was never saved, left by a crash
  if (qEnvironmentVariableIsSet("HEW_STARTUP_SOLVE"))
    QTimer::singleShot(0, &window, &MainWindow::solve);
  // Benchmarks: quit as soon as the 3D view has drawn its first frame.
  QTimer firstPaint;
  if (qEnvironmentVariableIsSet("HEW_EXIT_ON_FIRST_PAINT")) {
    QObject::connect(&firstPaint, &QTimer::timeout, &app, [&window] {
      if (window.sceneView()->frameCount() > 0) QCoreApplication::quit();
    });
    firstPaint.start(5);
  }
  return QApplication::exec();
}

}  // namespace

void registerGuiCommand(CLI::App& app, cli::CommandContext& context) {
  struct Args {
    std::string session;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd =
      app.add_subcommand("gui", "Open the workbench window (on SESSION, or the sample session)");
  cmd->add_option("session", a->session,
                  "session file, folder with session.json, or folder of pose CSV files");
  cmd->callback([a, &context, argv0 = std::string("handeye-workbench")] {
    context.exitCode = runGui(argv0, a->session);
  });
}

std::vector<std::string> guiArguments(int argc, char** argv) {
  std::vector<std::string> args;
  for (int i = 1; i < argc; ++i) args.emplace_back(argv[i]);
  if (args.empty()) {
    const std::string sample = findSampleSession(argv[0]);
    if (hasDisplay()) return {"gui", sample};
    if (sample.empty()) {
      std::cerr << "error: no display and no sample session found; run handeye-workbench report "
                   "SESSION\n";
      return {"report"};  // CLI11 then says what is missing
    }
    std::cout << "no display: writing the report of the sample session to ./handeye-report\n";
    return {"report", sample, "--report", "handeye-report"};
  }
  if (args[0] == "--headless") {
    args[0] = "report";
    return args;
  }
  if (args[0] == "--gui") {
    args[0] = "gui";
    if (args.size() == 1) args.push_back(findSampleSession(argv[0]));
    return args;
  }
  if (args.size() == 1 && args[0][0] != '-' && looksLikeSession(argv[1])) return {"gui", args[0]};
  return args;
}

}  // namespace hew::gui
