// One guided policy in every front end (issue 11): for the same session and options, the
// CLI (`acquire --suggest`, after `acquire --camera sim --auto-poses` recorded the session)
// and the GUI's guided and live panels propose the same next pose (to 1e-12) with the same
// mount and the same retakes; once `calibrate` stored a result, all three use its X.
#include "gui/GuidedPanel.h"
#include "gui/LivePanel.h"
#include "gui/SessionDocument.h"
#include "session/SessionJson.h"

#include <QApplication>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

using namespace hew;

namespace {

int runCli(const QStringList& args, QString* output) {
  QProcess p;
  p.setProcessChannelMode(QProcess::MergedChannels);
  p.start(QStringLiteral(HEW_WORKBENCH_EXE), args);
  if (!p.waitForFinished(300000)) return -1;
  *output = QString::fromLocal8Bit(p.readAll());
  return p.exitCode();
}

nlohmann::json readJson(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) return {};
  return nlohmann::json::parse(f.readAll().toStdString(), nullptr, false);
}

double maxDifference(const geometry::Rigid3& a, const geometry::Rigid3& b) {
  return (a.matrix() - b.matrix()).cwiseAbs().maxCoeff();
}

}  // namespace

class GuidedPanelsTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { qputenv("HEW_NO_DIALOGS", "1"); }

  void cliAndBothPanelsProposeTheSamePose() {
    QTemporaryDir dir;
    const QString session = dir.filePath("cell/session.json");
    QString log;
    QCOMPARE(runCli({"acquire", dir.filePath("cell"), "--camera", "sim", "--robot", "sim",
                     "--auto-poses", "--count", "5"},
                    &log),
             0);
    for (const bool calibrated : {false, true}) {
      if (calibrated) QVERIFY2(runCli({"calibrate", session}, &log) == 0, qPrintable(log));
      const QString json = dir.filePath(calibrated ? "solved.json" : "estimated.json");
      QVERIFY2(runCli({"acquire", session, "--suggest", json}, &log) == 0, qPrintable(log));
      const nlohmann::json cli = readJson(json);
      QVERIFY2(cli.is_object() && cli.value("found", false), qPrintable(log));
      auto cliPose = session::rigidFromJson16(cli["base_from_gripper"], "base_from_gripper");
      QVERIFY(cliPose.hasValue());
      QCOMPARE(QString::fromStdString(cli["mount"]), calibrated ? "solved" : "estimate");

      auto s = session::loadSession(session.toStdString());
      QVERIFY(s.hasValue());
      QCOMPARE(s->result.has_value(), calibrated);
      gui::SessionDocument doc;
      doc.adopt(*s, session);
      gui::GuidedPanel guided;
      gui::LivePanel live(&doc);
      guided.show();
      live.show();
      QVERIFY(QTest::qWaitForWindowExposed(&guided));
      guided.setFrom(doc, std::make_shared<widgets::SceneSnapshot>(doc.snapshot(-1)));
      live.documentChanged();
      QTRY_VERIFY_WITH_TIMEOUT(!guided.advicePending() && guided.proposal().has_value(), 60000);
      QTRY_VERIFY_WITH_TIMEOUT(!live.advicePending() && live.proposal().has_value(), 60000);
      for (const jobs::Proposal* p : {&*guided.proposal(), &*live.proposal()}) {
        QVERIFY2(p->found(), p->next().message.c_str());
        QVERIFY(p->next().baseFromGripper.has_value());
        const double d = maxDifference(*p->next().baseFromGripper, *cliPose);
        QVERIFY2(d <= 1e-12, qPrintable(QString("the panel's next pose differs from the CLI's by "
                                                "%1")
                                            .arg(d)));
        QCOMPARE(jobs::proposalToJson(*p).dump(), cli.dump());
      }
      // The panel's text (app/gui/SuggestionText.h): the target in the robot's convention
      // first, the tool move and the predicted 1σ, then the CLI's message itself.
      const QString text = guided.suggestionText();
      QVERIFY2(text.startsWith("Target: "), qPrintable(text));
      QVERIFY2(text.contains("\n" + QString::fromStdString(cli["message"])), qPrintable(text));
    }
  }
};

QTEST_MAIN(GuidedPanelsTest)
#include "GuidedPanelsTest.moc"
