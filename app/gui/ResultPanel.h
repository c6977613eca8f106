#pragma once
// The calibrated transforms of the displayed method in every form a technician needs:
// 4×4 matrix, translation, quaternion (x y z w), axis-angle, roll-pitch-yaw (REP-103), each
// with its 1σ; copy to the clipboard and export.

#include "gui/SessionDocument.h"

#include <QWidget>

class QTextBrowser;
class QPushButton;

namespace hew::gui {

class ResultPanel : public QWidget {
  Q_OBJECT
 public:
  explicit ResultPanel(QWidget* parent = nullptr);
  void setFrom(const SessionDocument& doc);
  void setMessage(const QString& html);  // an error or a note instead of a result
  QString plainText() const;
  // Text of one transform (also used by the HTML report).
  static QString transformHtml(const QString& name, const geometry::Rigid3& t,
                               const handeye::Uncertainty* sigma);

 signals:
  void exportRequested();

 private:
  QTextBrowser* text_;
  QPushButton* copy_;
  QPushButton* export_;
};

}  // namespace hew::gui
