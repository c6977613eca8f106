#pragma once
// The sample list's view: a table whose columns fit the narrow samples dock. The use box,
// the id and the residuals as wide as their contents, the state up to its words, and the
// reason ("Why") the rest of the width, elided (its tooltip has the whole text), so that
// State, Rot., Trans. and Why are in view without scrolling at 1366×768 and 1920×1080 (the
// review: the residuals were off to the right). Columns after Why (the test statistic) are
// reached by scrolling.

#include <QTableView>

namespace hew::gui {

class SampleTable : public QTableView {
  Q_OBJECT
 public:
  explicit SampleTable(QWidget* parent = nullptr);
  void setModel(QAbstractItemModel* model) override;
  // Sets the column widths for the viewport's width (called on resize and on new contents).
  void fitColumns();

 protected:
  void resizeEvent(QResizeEvent* e) override;

 private:
  bool fitting_ = false;
};

}  // namespace hew::gui
