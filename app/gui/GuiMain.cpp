// hew::gui::runGuiOrHeadless, called first by app/main.cpp:
//   handeye-workbench                     GUI on the sample session when a display is present,
//                                         otherwise the headless report of that session
//   handeye-workbench --gui [SESSION]     the GUI
//   handeye-workbench SESSION             the GUI on SESSION (a .json document or a CSV folder)
//   handeye-workbench --headless SESSION [--report DIR] [--max-rotation-residual-deg X]
//                                         [--max-translation-residual-mm Y]
// Anything else returns −1 and the CLI subcommands run.
#include "gui/HeadlessReport.h"
#include "gui/MainWindow.h"
#include "widgets/OffscreenRenderer.h"
#include "widgets/SceneView.h"

#include <QApplication>
#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QTimer>

#include <cstdlib>
#include <cstring>
#include <iostream>

// The .qrc lives in the static library hew_gui: its initialiser must be referenced.
static void initWorkbenchResources() { Q_INIT_RESOURCE(workbench); }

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

QString findSampleSession(const char* argv0) {
  QStringList candidates;
  const QString exeDir = QFileInfo(QString::fromLocal8Bit(argv0)).absolutePath();
  candidates << exeDir + "/../share/handeye-workbench/projects/sample-eye-in-hand"
             << QString(HEW_INSTALLED_PROJECTS_DIR) + "/sample-eye-in-hand"
             << QString(HEW_PROJECTS_DIR) + "/sample-eye-in-hand";
  for (const auto& c : candidates)
    if (QFileInfo::exists(c + "/robot_poses.csv")) return QDir(c).absolutePath();
  return {};
}

bool looksLikeSession(const QString& p) {
  const QFileInfo info(p);
  if (info.isDir()) return QFileInfo::exists(info.absoluteFilePath() + "/robot_poses.csv");
  return info.isFile() && p.endsWith(".json", Qt::CaseInsensitive);
}

int runGui(int argc, char** argv, const QString& session) {
  initWorkbenchResources();
  QApplication::setOrganizationName("HandEyeWorkbench");
  QApplication::setApplicationName("handeye-workbench");
  QApplication::setApplicationVersion("0.1.0");
  widgets::quietVtkOutput();
  QApplication app(argc, argv);
  QApplication::setWindowIcon(QIcon(":/hew/handeye-workbench.svg"));
  QApplication::setDesktopFileName("handeye-workbench");
  MainWindow window;
  window.show();
  if (!session.isEmpty()) window.openPath(session);
  if (qEnvironmentVariableIsSet("HEW_STARTUP_SOLVE")) QTimer::singleShot(0, &window, &MainWindow::solve);
  // Benchmarks: quit as soon as the 3D view has drawn its first frame.
  QTimer firstPaint;
  if (qEnvironmentVariableIsSet("HEW_EXIT_ON_FIRST_PAINT")) {
    QObject::connect(&firstPaint, &QTimer::timeout, &app, [&window] {
      if (window.sceneView()->frameCount() > 0) QCoreApplication::quit();
    });
    firstPaint.start(5);
  }
  return app.exec();
}

int runHeadlessMain(int argc, char** argv) {
  HeadlessOptions o;
  QString error;
  for (int i = 0; i < argc; ++i)
    if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0) {
      std::cout << headlessUsage();
      return 0;
    }
  if (!parseHeadlessArguments(argc, argv, &o, &error)) {
    std::cerr << "error: " << error.toStdString() << "\n" << headlessUsage();
    return 2;
  }
  // QImage's PNG writer needs no platform plugin; a QCoreApplication is enough.
  int qargc = 1;
  char name[] = "handeye-workbench";
  char* qargv[] = {name, nullptr};
  QCoreApplication app(qargc, qargv);
  return runHeadless(o, std::cout, std::cerr);
}

}  // namespace

int runGuiOrHeadless(int argc, char** argv) {
  if (argc >= 2 && std::strcmp(argv[1], "--headless") == 0) return runHeadlessMain(argc - 2, argv + 2);
  if (argc >= 2 && std::strcmp(argv[1], "--gui") == 0) {
    const QString session = argc >= 3 ? QString::fromLocal8Bit(argv[2]) : findSampleSession(argv[0]);
    return runGui(1, argv, session);
  }
  if (argc == 1) {
    const QString sample = findSampleSession(argv[0]);
    if (hasDisplay()) return runGui(argc, argv, sample);
    if (sample.isEmpty()) {
      std::cerr << "error: no display and no sample session found; run handeye-workbench --headless SESSION\n";
      return 2;
    }
    std::cout << "no display: writing the headless report of the sample session to ./handeye-report\n";
    std::string s = sample.toStdString();
    char flag[] = "--report";
    char dir[] = "handeye-report";
    char* args[] = {s.data(), flag, dir};
    return runHeadlessMain(3, args);
  }
  if (argc == 2 && argv[1][0] != '-' && looksLikeSession(QString::fromLocal8Bit(argv[1])) && hasDisplay())
    return runGui(1, argv, QString::fromLocal8Bit(argv[1]));
  return -1;
}

}  // namespace hew::gui
