#include "gui/SampleTableModel.h"

#include "widgets/Palette.h"

#include <QPainter>
#include <QPixmap>

#include <cmath>

namespace hew::gui {

SampleTableModel::SampleTableModel(QObject* parent) : QAbstractTableModel(parent) {}

QIcon SampleTableModel::stateIcon(widgets::SampleState s) {
  static QIcon cache[6];  // one per SampleState
  QIcon& icon = cache[static_cast<int>(s)];
  if (!icon.isNull()) return icon;
  QPixmap pm(16, 16);
  pm.fill(Qt::transparent);
  QPainter p(&pm);
  p.setRenderHint(QPainter::Antialiasing);
  const auto c = widgets::stateColor(s);
  p.setBrush(QColor::fromRgbF(c.r, c.g, c.b));
  p.setPen(QPen(QColor(40, 40, 40), 1));
  // Shapes differ too, for colour-blind users: disc good, triangle over threshold,
  // square inconsistent, ring excluded, cross rejected, dotted ring pending.
  switch (s) {
    case widgets::SampleState::Good:
      p.drawEllipse(QRectF(2, 2, 12, 12));
      break;
    case widgets::SampleState::OverThreshold: {
      const QPointF tri[3] = {{8, 1.5}, {14.5, 14}, {1.5, 14}};
      p.drawPolygon(tri, 3);
      break;
    }
    case widgets::SampleState::Inconsistent:
      p.drawRect(QRectF(2.5, 2.5, 11, 11));
      break;
    case widgets::SampleState::Excluded:
      p.setBrush(Qt::NoBrush);
      p.setPen(QPen(QColor::fromRgbF(c.r, c.g, c.b), 2));
      p.drawEllipse(QRectF(3, 3, 10, 10));
      break;
    case widgets::SampleState::Rejected:
      p.setPen(QPen(QColor::fromRgbF(c.r, c.g, c.b), 3));
      p.drawLine(3, 3, 13, 13);
      p.drawLine(3, 13, 13, 3);
      break;
    case widgets::SampleState::Pending:  // a dashed ring: not detected yet
      p.setBrush(Qt::NoBrush);
      p.setPen(QPen(QColor::fromRgbF(c.r, c.g, c.b), 2, Qt::DotLine));
      p.drawEllipse(QRectF(3, 3, 10, 10));
      break;
  }
  p.end();
  icon = QIcon(pm);
  return icon;
}

void SampleTableModel::setSnapshot(std::shared_ptr<const widgets::SceneSnapshot> snapshot) {
  if (!snapshot) snapshot = std::make_shared<const widgets::SceneSnapshot>();
  if (snapshot->samples.size() != rows().size()) {
    beginResetModel();
    snapshot_ = std::move(snapshot);
    endResetModel();
    return;
  }
  snapshot_ = std::move(snapshot);
  if (!rows().empty())
    emit dataChanged(index(0, 0), index(static_cast<int>(rows().size()) - 1, ColumnCount - 1));
}

int SampleTableModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(rows().size());
}
int SampleTableModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : ColumnCount;
}

QVariant SampleTableModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= static_cast<int>(rows().size())) return {};
  const auto& s = rows()[static_cast<size_t>(index.row())];
  const bool used =
      s.state != widgets::SampleState::Excluded && s.state != widgets::SampleState::Rejected;
  switch (index.column()) {
    case Include:
      if (role == Qt::CheckStateRole) return used ? Qt::Checked : Qt::Unchecked;
      if (role == Qt::ToolTipRole) return tr("Use this sample in the solve");
      break;
    case Id:
      if (role == Qt::DisplayRole) return QString::fromStdString(s.id);
      break;
    case State:
      if (role == Qt::DisplayRole) return QString(widgets::sampleStateName(s.state));
      if (role == Qt::DecorationRole) return stateIcon(s.state);
      if (role == Qt::ToolTipRole && !s.reason.empty()) return QString::fromStdString(s.reason);
      break;
    case RotationResidual:
      if (role == Qt::DisplayRole)
        return std::isfinite(s.rotationResidualDeg) ? QString::number(s.rotationResidualDeg, 'f', 3)
                                                    : QString("–");
      if (role == Qt::TextAlignmentRole) return int(Qt::AlignRight | Qt::AlignVCenter);
      break;
    case TranslationResidual:
      if (role == Qt::DisplayRole)
        return std::isfinite(s.translationResidualMm)
                   ? QString::number(s.translationResidualMm, 'f', 2)
                   : QString("–");
      if (role == Qt::TextAlignmentRole) return int(Qt::AlignRight | Qt::AlignVCenter);
      break;
    case Test:
      if (role == Qt::DisplayRole)
        return std::isfinite(s.testSigmas) ? QString::number(s.testSigmas, 'f', 1) : QString("–");
      if (role == Qt::ToolTipRole && std::isfinite(s.predictedRotationDeg))
        return tr("Predicted by the other samples %1° / %2 mm%3 away: %4σ of the estimated noise")
            .arg(s.predictedRotationDeg, 0, 'f', 3)
            .arg(s.predictedTranslationMm, 0, 'f', 2)
            .arg(std::isfinite(s.predictedPx) ? tr(" / %1 px").arg(s.predictedPx, 0, 'f', 2)
                                              : QString())
            .arg(s.testSigmas, 0, 'f', 1);
      if (role == Qt::TextAlignmentRole) return int(Qt::AlignRight | Qt::AlignVCenter);
      break;
    case Reason:
      if (role == Qt::DisplayRole || role == Qt::ToolTipRole)
        return QString::fromStdString(s.reason);
      break;
    default:
      break;
  }
  if (role == Qt::ForegroundRole && !used) return QColor(130, 130, 130);
  if (role == Qt::ForegroundRole &&
      (s.state == widgets::SampleState::Inconsistent ||
       s.state == widgets::SampleState::OverThreshold) &&
      (index.column() == RotationResidual || index.column() == TranslationResidual ||
       index.column() == State)) {
    const auto c = widgets::stateColor(s.state);
    return QColor::fromRgbF(c.r * 0.8, c.g * 0.8, c.b * 0.8);
  }
  return {};
}

QVariant SampleTableModel::headerData(int section, Qt::Orientation o, int role) const {
  if (o == Qt::Horizontal && role == Qt::ToolTipRole) {
    // Short titles (the dock is narrow): what they stand for.
    if (section == RotationResidual) return tr("Rotation residual (degrees)");
    if (section == TranslationResidual) return tr("Translation residual (mm)");
    if (section == Reason) return tr("Why the sample has its state (full text in its tooltip)");
  }
  if (o != Qt::Horizontal || role != Qt::DisplayRole) return {};
  switch (section) {
    case Include:
      return tr("Use");
    case Id:
      return tr("Id");
    case State:
      return tr("State");
    case RotationResidual:
      return tr("Rot.°");
    case TranslationResidual:
      return tr("mm");
    case Test:
      return tr("Test (σ)");
    case Reason:
      return tr("Why");
    default:
      return {};
  }
}

Qt::ItemFlags SampleTableModel::flags(const QModelIndex& index) const {
  Qt::ItemFlags f = QAbstractTableModel::flags(index);
  if (index.column() == Include && index.row() < static_cast<int>(rows().size()) &&
      rows()[static_cast<size_t>(index.row())].state != widgets::SampleState::Rejected)
    f |= Qt::ItemIsUserCheckable;
  return f;
}

bool SampleTableModel::setData(const QModelIndex& index, const QVariant& value, int role) {
  if (index.column() != Include || role != Qt::CheckStateRole) return false;
  emit includeToggled(index.row(), value.toInt() == Qt::Checked);
  return true;  // the document changes through a command; the snapshot refresh updates us
}

}  // namespace hew::gui
