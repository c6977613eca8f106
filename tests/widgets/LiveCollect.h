#pragma once
// For the widget tests: a technician's loop in the Live panel on the simulated cell. Connect,
// take a sample, send the (simulated) arm to the guided suggestion, take the next one once the
// overlay shows the board. A view the detector misses is kept, rejected with its reason, and
// the next one is taken. QVERIFY-style: call through QVERIFY(collectInSimulatedCell(...)).
#include "gui/LiveAcquisition.h"
#include "gui/LivePanel.h"
#include "gui/MainWindow.h"

#include <QComboBox>
#include <QDockWidget>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QTest>

namespace hew::testdata {

struct LiveCollect {
  size_t taken = 0, usable = 0, moved = 0;
  QString failure;  // empty when the loop finished
};

// Connects the simulated cell (camera and robot "sim") with its session in `sessionDir`.
inline bool connectSimulatedCell(gui::MainWindow& w, const QString& sessionDir, QString* why) {
  auto* liveDock = w.findChild<QDockWidget*>("dock_live");
  if (!liveDock) return *why = "no live dock", false;
  liveDock->raise();
  gui::LivePanel* live = w.livePanel();
  live->findChild<QComboBox*>("liveCamera")->setCurrentText("sim");
  live->findChild<QComboBox*>("liveRobot")->setCurrentText("sim");
  live->findChild<QLineEdit*>("liveSessionDir")->setText(sessionDir);
  QSignalSpy connected(live->acquisition(), &gui::LiveAcquisition::connected);
  QTest::mouseClick(live->findChild<QPushButton*>("liveConnect"), Qt::LeftButton);
  if (connected.count() == 0 && !connected.wait(30000)) return *why = "no connection", false;
  if (!connected.at(0).at(0).toBool()) return *why = connected.at(0).at(1).toString(), false;
  for (int k = 0; k < 300 && !(live->framesShown() >= 3 && live->lastFrameHadTarget()); ++k)
    QTest::qWait(100);
  if (!live->lastFrameHadTarget()) return *why = "the camera does not see the target", false;
  return true;
}

// Takes samples until `wanted` are usable (at most wanted + 4 taken).
inline LiveCollect collectInSimulatedCell(gui::MainWindow& w, size_t wanted) {
  LiveCollect c;
  gui::LivePanel* live = w.livePanel();
  QSignalSpy recorded(live, &gui::LivePanel::sampleRecorded);
  while (c.usable < wanted && c.taken < wanted + 4) {
    live->takeSample();
    if (!recorded.wait(30000)) return c.failure = "no sample recorded", c;
    ++c.taken;
    if (w.document()->samples().size() != c.taken) return c.failure = "sample not in document", c;
    if (w.document()->samples().back().state == session::SampleState::Detected)
      ++c.usable;
    else
      qInfo("sample %zu rejected: %s", c.taken, w.document()->samples().back().reason.c_str());
    if (c.usable == wanted) break;
    // The next suggestion is computed in a worker after the sample is in the document.
    for (int k = 0; k < 200 && live->advicePending(); ++k) QTest::qWait(100);
    if (!live->suggestion())
      return c.failure = "no suggestion: " + live->findChild<QLabel*>("liveNext")->text(), c;
    if (!live->findChild<QLabel*>("liveNext")->text().contains("Distance to go"))
      return c.failure = "the suggestion does not say the distance to go", c;
    QSignalSpy note(live->acquisition(), &gui::LiveAcquisition::message);
    live->moveSimulatedRobotToSuggestion();
    if (!note.wait(10000)) return c.failure = "the arm did not answer", c;
    qInfo("move: %s", qPrintable(note.at(0).at(0).toString()));
    c.moved += note.at(0).at(0).toString().contains("moved");
    const long long before = live->framesShown();
    for (int k = 0; k < 100 && live->framesShown() < before + 2; ++k) QTest::qWait(100);
  }
  if (c.usable < wanted) c.failure = "too few usable samples";
  return c;
}

}  // namespace hew::testdata
