#pragma once
// Solver setup (setup, motion set, methods, thresholds), run/cancel, and the comparison of
// every method in a table; choosing a row shows that method's result in every view.

#include "gui/SessionDocument.h"

#include <QWidget>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QPushButton;
class QTableWidget;
class QLabel;

namespace hew::gui {

class SolverPanel : public QWidget {
  Q_OBJECT
 public:
  explicit SolverPanel(QWidget* parent = nullptr);
  void setFrom(const SessionDocument& doc);  // re-reads; emits nothing
  void setRunning(bool running);

 signals:
  void settingsEdited(const hew::gui::SolverSettings& settings, const QString& what);
  void solveRequested();
  void cancelRequested();
  void methodChosen(int resultIndex);

 private:
  SolverSettings collect() const;
  void emitEdit(const QString& what);
  QComboBox* setup_;
  QComboBox* motions_;
  QCheckBox* methods_[7];
  QCheckBox* rejectOutliers_ = nullptr;
  QDoubleSpinBox* maxRot_;
  QDoubleSpinBox* maxTrans_;
  QPushButton* solve_;
  QPushButton* cancel_;
  QTableWidget* table_;
  QLabel* status_;
  SolverSettings current_;
  bool updating_ = false;
};

}  // namespace hew::gui
