// The window's mode switch between the hand-eye workbench and the two pages of issues 13
// and 14 (self-calibration without a target, visual servoing). Part of MainWindow.
#include "gui/MainWindow.h"
#include "gui/SelfCalibPanel.h"
#include "gui/ServoPanel.h"
#include "widgets/SceneView.h"

#include <QAction>
#include <QActionGroup>
#include <QDockWidget>
#include <QStackedWidget>
#include <QToolBar>
#include <QVBoxLayout>

namespace hew::gui {

void MainWindow::buildPages() {
  selfCalib_ = new SelfCalibPanel;
  servo_ = new ServoPanel;
  pages_ = new QStackedWidget;
  pages_->setObjectName("pages");
  pages_->addWidget(scene_);  // Page::HandEye
  pages_->addWidget(selfCalib_);
  pages_->addWidget(servo_);
  for (int i = 0; i < pages_->count(); ++i)
    pagePolicies_.push_back(pages_->widget(i)->sizePolicy());
  minimumFromCurrentPage();
  // The error banner above the pages: an error stays in view, in place, until dismissed or
  // replaced (the status line alone was off-screen on a small window).
  auto* central = new QWidget;
  auto* column = new QVBoxLayout(central);
  column->setContentsMargins(0, 0, 0, 0);
  column->setSpacing(0);
  column->addWidget(buildErrorBanner());
  column->addWidget(pages_, 1);
  setCentralWidget(central);
  auto message = [this](const QString& text, bool error) { setMessage(text, error); };
  connect(selfCalib_, &SelfCalibPanel::statusMessage, this, message);
  connect(servo_, &ServoPanel::statusMessage, this, message);

  auto* bar = addToolBar(tr("Mode"));
  bar->setObjectName("modeToolbar");
  bar->setMovable(false);
  bar->setToolButtonStyle(Qt::ToolButtonTextOnly);
  auto* group = new QActionGroup(this);
  const std::pair<Page, QString> modes[] = {
      {Page::HandEye, tr("Hand-eye calibration")},
      {Page::SelfCalibration, tr("Self-calibration (no target)")},
      {Page::Servo, tr("Visual servoing")}};
  for (const auto& [page, text] : modes) {
    const int i = static_cast<int>(page);
    auto* a = new QAction(text, this);
    a->setObjectName(QString("page_%1").arg(i));
    a->setCheckable(true);
    a->setShortcut(QKeySequence(QString("Ctrl+%1").arg(i + 1)));
    a->setToolTip(QString("%1 (Ctrl+%2)").arg(text).arg(i + 1));
    group->addAction(a);
    bar->addAction(a);
    connect(a, &QAction::triggered, this, [this, page = page] { showPage(page); });
    pageActions_[i] = a;
  }
  pageActions_[0]->setChecked(true);
}

void MainWindow::showPage(Page page) {
  if (page == page_) return;
  if (page_ == Page::HandEye) handEyeState_ = saveState();
  page_ = page;
  pages_->setCurrentIndex(static_cast<int>(page));
  minimumFromCurrentPage();
  if (page == Page::HandEye)
    restoreState(handEyeState_);
  else
    for (auto* d : findChildren<QDockWidget*>()) d->hide();
  pageActions_[static_cast<int>(page)]->setChecked(true);
  pages_->currentWidget()->setFocus();
}

// A QStackedWidget is at least as large as its largest page's minimum: the servo page's
// controls (722 × 488) left the hand-eye page's plots dock at most 171 px of a 1366×768
// window. A hidden page's size policy is set to Ignored, so that only the shown page counts.
void MainWindow::minimumFromCurrentPage() {
  for (int i = 0; i < pages_->count(); ++i)
    pages_->widget(i)->setSizePolicy(i == pages_->currentIndex()
                                         ? pagePolicies_[static_cast<size_t>(i)]
                                         : QSizePolicy(QSizePolicy::Ignored, QSizePolicy::Ignored));
  pages_->updateGeometry();
}

void MainWindow::runCurrentPage() {
  switch (page_) {
    case Page::HandEye:
      solve();
      break;
    case Page::SelfCalibration:
      selfCalib_->run();
      break;
    case Page::Servo:
      servo_->start();
      break;
  }
}

void MainWindow::cancelCurrentPage() {
  switch (page_) {
    case Page::HandEye:
      cancelSolve();
      break;
    case Page::SelfCalibration:
      selfCalib_->cancel();
      break;
    case Page::Servo:
      servo_->stop();
      break;
  }
}

}  // namespace hew::gui
