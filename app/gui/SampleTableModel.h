#pragma once
#include <memory>
// The sample list: include checkbox, id, state (icon + words), residuals, reason.
// Read-only view of a snapshot; toggling the checkbox asks for an undoable command.

#include "widgets/SceneSnapshot.h"

#include <QAbstractTableModel>
#include <QIcon>

#include <vector>

namespace hew::gui {

class SampleTableModel : public QAbstractTableModel {
  Q_OBJECT
 public:
  enum Column {
    Include,
    Id,
    State,
    RotationResidual,
    TranslationResidual,
    Reason,  // after the residuals, the rest of the narrow dock's width (elided; SampleTable)
    Test,
    ColumnCount
  };
  explicit SampleTableModel(QObject* parent = nullptr);
  void setSnapshot(std::shared_ptr<const widgets::SceneSnapshot> snapshot);
  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role) const override;
  QVariant headerData(int section, Qt::Orientation o, int role) const override;
  Qt::ItemFlags flags(const QModelIndex& index) const override;
  bool setData(const QModelIndex& index, const QVariant& value, int role) override;
  static QIcon stateIcon(widgets::SampleState s);

 signals:
  void includeToggled(int row, bool include);

 private:
  std::shared_ptr<const widgets::SceneSnapshot> snapshot_ =
      std::make_shared<const widgets::SceneSnapshot>();
  const std::vector<widgets::SampleView>& rows() const { return snapshot_->samples; }
};

}  // namespace hew::gui
