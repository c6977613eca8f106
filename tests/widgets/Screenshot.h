#pragma once
// The widget tests' screenshots: saved to $HEW_SCREENSHOT_DIR/NAME.png when that is set.

#include <QString>
#include <QTest>
#include <QWidget>

namespace hew::testdata {

inline void screenshot(QWidget* w, const QString& name) {
  const QString dir = qEnvironmentVariable("HEW_SCREENSHOT_DIR");
  if (dir.isEmpty()) return;
  QTest::qWait(400);
  w->grab().save(dir + "/" + name + ".png");
}

}  // namespace hew::testdata
