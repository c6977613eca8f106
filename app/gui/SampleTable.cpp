#include "gui/SampleTable.h"

#include "gui/SampleTableModel.h"

#include <QHeaderView>
#include <QScrollBar>
#include <QTimer>

#include <algorithm>

namespace hew::gui {

namespace {
// Narrowest useful widths: the state's icon with a letter, a reason of a few letters.
constexpr int kMinStateWidth = 34;
constexpr int kMinReasonWidth = 48;
}  // namespace

SampleTable::SampleTable(QWidget* parent) : QTableView(parent) {
  setObjectName("sampleTable");
  setSelectionBehavior(QAbstractItemView::SelectRows);
  setSelectionMode(QAbstractItemView::ExtendedSelection);
  setTextElideMode(Qt::ElideRight);
  setAlternatingRowColors(true);
  setWordWrap(false);
  verticalHeader()->hide();
  verticalHeader()->setDefaultSectionSize(20);
  horizontalHeader()->setStretchLastSection(false);
  horizontalHeader()->setSectionResizeMode(QHeaderView::Interactive);
  horizontalHeader()->setMinimumSectionSize(16);
}

void SampleTable::setModel(QAbstractItemModel* model) {
  QTableView::setModel(model);
  // New rows or new words (a solve's states and reasons) change the contents' widths. After
  // the view has taken them in: a queued fit.
  auto later = [this] { QTimer::singleShot(0, this, &SampleTable::fitColumns); };
  connect(model, &QAbstractItemModel::modelReset, this, later);
  connect(model, &QAbstractItemModel::dataChanged, this, later);
  connect(model, &QAbstractItemModel::rowsInserted, this, later);
  fitColumns();
}

void SampleTable::resizeEvent(QResizeEvent* e) {
  QTableView::resizeEvent(e);
  fitColumns();
}

void SampleTable::fitColumns() {
  if (model() == nullptr || fitting_) return;
  fitting_ = true;  // setting a width resizes the viewport's contents, not the viewport
  using M = SampleTableModel;
  QHeaderView* header = horizontalHeader();
  // The header's words with the style's margins, or the widest cell.
  auto contents = [&](int column) {
    const QString title = model()->headerData(column, Qt::Horizontal).toString();
    return std::max(sizeHintForColumn(column), header->fontMetrics().horizontalAdvance(title) + 10);
  };
  int fixed = 0;
  for (int column : {M::Include, M::Id, M::RotationResidual, M::TranslationResidual}) {
    const int w = contents(column);
    header->resizeSection(column, w);
    fixed += w;
  }
  // The state and the reason share what is left; the state keeps its words while the reason
  // can still show a few letters, then gives way down to its icon.
  const int rest = viewport()->width() - fixed;
  const int reason = std::max(kMinReasonWidth, rest - contents(M::State));
  header->resizeSection(M::State, std::max(kMinStateWidth, rest - reason));
  header->resizeSection(M::Reason, reason);
  header->resizeSection(M::Test, contents(M::Test));
  horizontalScrollBar()->setValue(0);
  fitting_ = false;
}

}  // namespace hew::gui
