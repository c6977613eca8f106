// GUI monkey test (issue 17, label gui): a real MainWindow under Xvfb takes random actions —
// menu actions, buttons, check boxes, combo boxes, spin boxes, table selections, page switches
// and shortcuts (F5, Esc, undo, redo), with random pauses — on the sample session and on a
// synthetic session with corrupted samples. Any modal dialog it opens is dismissed. After every
// run: no crash, the window still answers, and the worker returns to idle (no stuck job).
// HEW_MONKEY_ACTIONS (default 600 per session) and HEW_MONKEY_SEED set the run.
#include "SyntheticSamples.h"
#include "gui/MainWindow.h"

#include <QAbstractButton>
#include <QAbstractItemView>
#include <QAbstractSpinBox>
#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDialog>
#include <QDir>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFile>
#include <QMenu>
#include <QMessageBox>
#include <QPointer>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include <map>
#include <random>

using namespace hew;

namespace {

const QString kSample = QStringLiteral(HEW_SOURCE_DIR "/projects/sample-eye-in-hand");

// Actions that would end the run or leave the test's folder.
bool forbidden(const QString& text) {
  static const QStringList words = {"quit", "exit", "close", "recent", "about"};
  const QString t = text.toLower();
  for (const auto& w : words)
    if (t.contains(w)) return true;
  return false;
}

bool visibleAndEnabled(QWidget* w) { return w->isVisible() && w->isEnabled(); }

class Monkey {
 public:
  Monkey(gui::MainWindow& w, unsigned seed) : w_(w), rng_(seed) {}

  QString act() {
    switch (pick(9)) {
      case 0:
        return triggerAction();
      case 1:
        return clickButton();
      case 2:
        return toggleCheckBox();
      case 3:
        return changeCombo();
      case 4:
        return changeSpin();
      case 5:
        return selectRow();
      case 6:
        return pressKey();
      case 7:
        return switchTab();
      default:
        QTest::qWait(pick(40));
        return "wait";
    }
  }

 private:
  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }

  template <class T>
  T* anyOf(const QList<T*>& all) {
    QList<T*> usable;
    for (T* x : all)
      if (visibleAndEnabled(x)) usable.push_back(x);
    return usable.isEmpty() ? nullptr : usable[pick(static_cast<int>(usable.size()))];
  }

  QString triggerAction() {
    QList<QAction*> actions;
    for (QMenu* m : w_.findChildren<QMenu*>())
      for (QAction* a : m->actions())
        if (a->isEnabled() && !a->isSeparator() && !a->menu() && !forbidden(a->text()))
          actions.push_back(a);
    if (actions.isEmpty()) return "no action";
    QAction* a = actions[pick(static_cast<int>(actions.size()))];
    const QString text = a->text();
    a->trigger();
    return "action " + text;
  }

  QString clickButton() {
    QAbstractButton* b = anyOf(w_.findChildren<QAbstractButton*>());
    if (!b || forbidden(b->text())) return "no button";
    const QString text = b->text();
    b->click();
    return "button " + text;
  }

  QString toggleCheckBox() {
    QCheckBox* c = anyOf(w_.findChildren<QCheckBox*>());
    if (!c) return "no check box";
    c->click();
    return "check " + c->text();
  }

  QString changeCombo() {
    QComboBox* c = anyOf(w_.findChildren<QComboBox*>());
    if (!c || c->count() == 0) return "no combo";
    c->setCurrentIndex(pick(c->count()));
    return "combo " + c->objectName() + " = " + c->currentText();
  }

  QString changeSpin() {
    if (QDoubleSpinBox* d = anyOf(w_.findChildren<QDoubleSpinBox*>())) {
      const double span = d->maximum() - d->minimum();
      d->setValue(d->minimum() + span * pick(1001) / 1000.0);
      return "spin " + d->objectName() + " = " + QString::number(d->value());
    }
    if (QSpinBox* s = anyOf(w_.findChildren<QSpinBox*>())) {
      s->setValue(s->minimum() + pick(std::max(1, std::min(s->maximum() - s->minimum(), 1000))));
      return "spin " + s->objectName() + " = " + QString::number(s->value());
    }
    return "no spin";
  }

  QString selectRow() {
    QAbstractItemView* v = anyOf(w_.findChildren<QAbstractItemView*>());
    if (!v || !v->model() || v->model()->rowCount() == 0) return "no rows";
    const int row = pick(v->model()->rowCount());
    v->setCurrentIndex(v->model()->index(row, 0));
    return "row " + QString::number(row) + " of " + v->objectName();
  }

  QString pressKey() {
    static const std::vector<std::pair<int, Qt::KeyboardModifiers>> keys = {
        {Qt::Key_F5, Qt::NoModifier},     {Qt::Key_Escape, Qt::NoModifier},
        {Qt::Key_Z, Qt::ControlModifier}, {Qt::Key_Y, Qt::ControlModifier},
        {Qt::Key_Down, Qt::NoModifier},   {Qt::Key_Up, Qt::NoModifier},
        {Qt::Key_Space, Qt::NoModifier},  {Qt::Key_Delete, Qt::NoModifier},
        {Qt::Key_K, Qt::ControlModifier}};
    const auto& k = keys[static_cast<size_t>(pick(static_cast<int>(keys.size())))];
    QWidget* target = QApplication::focusWidget() ? QApplication::focusWidget() : &w_;
    QTest::keyClick(target, static_cast<Qt::Key>(k.first), k.second);
    return "key " + QString::number(k.first, 16);
  }

  QString switchTab() {
    QTabWidget* t = anyOf(w_.findChildren<QTabWidget*>());
    if (!t || t->count() == 0) return "no tabs";
    t->setCurrentIndex(pick(t->count()));
    return "tab " + t->tabText(t->currentIndex());
  }

  gui::MainWindow& w_;
  std::mt19937 rng_;
};

}  // namespace

class MonkeyTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    qputenv("HEW_NO_DIALOGS", "1");
    QStandardPaths::setTestModeEnabled(true);
    // Any modal dialog the monkey opens (file dialogs, confirmations) is dismissed.
    auto* dismiss = new QTimer(this);
    connect(dismiss, &QTimer::timeout, [] {
      if (QWidget* m = QApplication::activeModalWidget()) {
        if (auto* d = qobject_cast<QDialog*>(m))
          d->reject();
        else
          m->close();
      }
      if (QWidget* p = QApplication::activePopupWidget()) p->close();
    });
    dismiss->start(30);
  }

  void sampleSession() { run(kSample, 1); }

  void syntheticSessionWithCorruptedSamples() {
    QTemporaryDir dir;
    testdata::SyntheticOptions o;
    o.count = 20;
    o.corrupted = {3, 9};
    testdata::writePoseCsv(testdata::syntheticSamples(o),
                           dir.filePath("robot_poses.csv").toStdString(),
                           dir.filePath("camera_poses.csv").toStdString());
    run(dir.path(), 2);
  }

 private:
  static void run(const QString& source, unsigned salt) {
    // A writable copy: the monkey may save.
    QTemporaryDir work;
    QVERIFY(copyTree(source, work.path()));
    const int actions = qEnvironmentVariableIsSet("HEW_MONKEY_ACTIONS")
                            ? qEnvironmentVariableIntValue("HEW_MONKEY_ACTIONS")
                            : 600;
    const unsigned seed =
        qEnvironmentVariableIsSet("HEW_MONKEY_SEED")
            ? static_cast<unsigned>(qEnvironmentVariableIntValue("HEW_MONKEY_SEED"))
            : 20261216u;
    QPointer<gui::MainWindow> w = new gui::MainWindow;
    w->resize(1366, 768);
    w->show();
    QVERIFY(QTest::qWaitForWindowExposed(w));
    QVERIFY(w->openPath(work.path()));
    Monkey monkey(*w, seed + salt);
    QStringList last;
    std::map<QString, int> kinds;  // what the run did, by kind (printed)
    for (int i = 0; i < actions && w; ++i) {
      const QString what = monkey.act();
      ++kinds[what.section(' ', 0, 0) == "no" ? what : what.section(' ', 0, 0)];
      last.push_back(what);
      if (last.size() > 20) last.pop_front();
      QCoreApplication::processEvents();
    }
    QString summary;
    for (const auto& [k, n] : kinds) summary += QString(" %1 %2,").arg(k).arg(n);
    qInfo("%d actions:%s", actions, qPrintable(summary));
    QVERIFY2(w, "the window was destroyed");
    // No stuck worker: a cancel brings the job back within seconds.
    w->cancelSolve();
    QElapsedTimer t;
    t.start();
    while (w->jobRunner()->isBusy() && t.elapsed() < 60000) QTest::qWait(20);
    QVERIFY2(!w->jobRunner()->isBusy(),
             qPrintable("the worker is still busy 60 s after a cancel; last actions: " +
                        last.join(", ")));
    // The window still answers: a solve of the (possibly edited) document ends.
    w->solve();
    t.restart();
    while (w->jobRunner()->isBusy() && t.elapsed() < 60000) QTest::qWait(20);
    QVERIFY(!w->jobRunner()->isBusy());
    delete w.data();  // without closeEvent: no save prompt
  }

  static bool copyTree(const QString& from, const QString& to) {
    QDir src(from);
    for (const QString& f : src.entryList(QDir::Files))
      if (!QFile::copy(src.filePath(f), QDir(to).filePath(f))) return false;
    for (const QString& d : src.entryList(QDir::Dirs | QDir::NoDotAndDotDot)) {
      if (!QDir(to).mkpath(d) || !copyTree(src.filePath(d), QDir(to).filePath(d))) return false;
      for (const QString& f : QDir(QDir(to).filePath(d)).entryList(QDir::Files))
        QFile::setPermissions(QDir(to).filePath(d + "/" + f), QFile::ReadOwner | QFile::WriteOwner);
    }
    for (const QString& f : QDir(to).entryList(QDir::Files))
      QFile::setPermissions(QDir(to).filePath(f), QFile::ReadOwner | QFile::WriteOwner);
    return true;
  }
};

QTEST_MAIN(MonkeyTest)
#include "MonkeyTest.moc"
