#pragma once
// For the widget tests that need the window's real message boxes (HEW_NO_DIALOGS=0): every
// QMessageBox that becomes the active modal widget is recorded (title and text) and answered
// with the button the test chose, so a test can assert what a technician is asked or told.
#include <QApplication>
#include <QMessageBox>
#include <QObject>
#include <QPushButton>
#include <QString>
#include <QStringList>
#include <QTimer>
#include <QtGlobal>

namespace hew::testdata {

class DialogAnswer : public QObject {
 public:
  // Answers with `button` when the box has it, else with its default (or escape) button.
  explicit DialogAnswer(QMessageBox::StandardButton button) : button_(button) {
    qputenv("HEW_NO_DIALOGS", "0");
    timer_.setInterval(20);
    QObject::connect(&timer_, &QTimer::timeout, this, [this] { poll(); });
    timer_.start();
  }
  ~DialogAnswer() override { qputenv("HEW_NO_DIALOGS", "1"); }
  DialogAnswer(const DialogAnswer&) = delete;
  DialogAnswer& operator=(const DialogAnswer&) = delete;

  void setButton(QMessageBox::StandardButton button) { button_ = button; }
  // "title\ntext" of every box answered so far.
  const QStringList& seen() const { return seen_; }
  int count() const { return static_cast<int>(seen_.size()); }
  QString last() const { return seen_.isEmpty() ? QString() : seen_.back(); }
  void clear() { seen_.clear(); }

 private:
  void poll() {
    auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
    if (box == nullptr || !box->isVisible()) return;
    seen_ << box->windowTitle() + "\n" + box->text();
    QAbstractButton* b = box->button(button_);
    if (b == nullptr) b = box->defaultButton();
    if (b == nullptr) b = box->escapeButton();
    if (b != nullptr)
      b->click();
    else
      box->close();
  }

  QMessageBox::StandardButton button_;
  QStringList seen_;
  QTimer timer_;
};

}  // namespace hew::testdata
