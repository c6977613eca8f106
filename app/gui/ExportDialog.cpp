#include "ExportDialog.h"

#include "handeye/HandEye.h"

#include <QClipboard>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFontDatabase>
#include <QFormLayout>
#include <QGuiApplication>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSplitter>
#include <QVBoxLayout>

namespace hew::gui {

namespace {

using session::ExportFormat;

QString formatTip(ExportFormat f) {
  switch (f) {
    case ExportFormat::Json:
      return QObject::tr(
          "Every method's result, the verdict and the residuals, as calibrate --json");
    case ExportFormat::OpenCvYaml:
      return QObject::tr("cv::FileStorage YAML: the 4×4 transform and the camera's intrinsics");
    case ExportFormat::Ros2Launch:
      return QObject::tr(
          "A launch.py that starts tf2_ros static_transform_publisher (ROS 2 "
          "Humble and later): ros2 launch FILE");
    case ExportFormat::Ros2Command:
      return QObject::tr(
          "The ros2 run tf2_ros static_transform_publisher command line, to paste "
          "into a terminal");
    case ExportFormat::Ros1Launch:
      return QObject::tr("A ROS 1 launch file with a static_transform_publisher node");
    case ExportFormat::Urdf:
      return QObject::tr("A fixed <joint> to paste into the robot's URDF or xacro");
    case ExportFormat::MoveItSamples:
      return QObject::tr("The samples as MoveIt Calibration reads them (no result needed)");
    case ExportFormat::EasyHandEye:
      return QObject::tr("easy_handeye2's calibration file, for its publisher");
    case ExportFormat::EasyHandEyeSamples:
      return QObject::tr("easy_handeye2's samples file (no result needed)");
    case ExportFormat::PoseCsv:
      return QObject::tr(
          "The camera poses, and the robot poses in FILE_robot.csv: the solve "
          "command's inputs (no result needed)");
    case ExportFormat::ProjectionCsv:
      return QObject::tr(
          "M = K[R|t] per sample, and the robot poses in FILE_robot.csv (needs "
          "intrinsics)");
  }
  return {};
}

bool carriesFrames(ExportFormat f) {
  return f == ExportFormat::Ros2Launch || f == ExportFormat::Ros2Command ||
         f == ExportFormat::Ros1Launch || f == ExportFormat::Urdf || f == ExportFormat::EasyHandEye;
}

}  // namespace

ExportDialog::ExportDialog(const session::Session& s, const QString& sessionFile, QWidget* parent)
    : QDialog(parent), session_(s) {
  setWindowTitle(tr("Export"));
  setObjectName("exportDialog");
  const QFileInfo info(sessionFile);
  folder_ = sessionFile.isEmpty() ? QDir::currentPath() : info.absolutePath();
  stem_ = sessionFile.isEmpty() ? QStringLiteral("calibration") : info.completeBaseName();

  formats_ = new QListWidget;
  formats_->setObjectName("exportFormats");
  formats_->setToolTip(tr("What to write; the preview on the right shows the file"));
  for (const auto& f : session::exportFormats()) {
    auto* item = new QListWidgetItem(tr(f.label));
    item->setData(Qt::UserRole, static_cast<int>(f.format));
    item->setToolTip(formatTip(f.format));
    formats_->addItem(item);
  }
  formats_->setMinimumWidth(formats_->sizeHintForColumn(0) + 24);

  method_ = new QComboBox;
  method_->setObjectName("exportMethod");
  method_->setToolTip(
      tr("Whose transform to write: the recommended method (the best "
         "leave-one-out predictor), another method, or the image refinement"));
  buildMethods();
  parent_ = new QLineEdit;
  parent_->setToolTip(
      tr("The frame the transform is given in: the tool flange eye-in-hand, the "
         "robot base eye-to-hand (as in your robot's URDF)"));
  child_ = new QLineEdit;
  child_->setToolTip(
      tr("The camera's optical frame (z forward, x right, y down), as its driver "
         "publishes it"));
  const session::FramePair f = session::exportFrames(session_, {});
  parent_->setText(QString::fromStdString(f.parent));
  child_->setText(QString::fromStdString(f.child));
  output_ = new QLineEdit;
  output_->setObjectName("exportOutput");
  output_->setToolTip(tr("The file to write; it is written whole or not at all"));
  auto* browse = new QPushButton(tr("Browse…"));
  browse->setToolTip(tr("Choose the file to write"));
  auto* outputRow = new QHBoxLayout;
  outputRow->addWidget(output_, 1);
  outputRow->addWidget(browse);

  auto* form = new QFormLayout;
  form->addRow(tr("Transform of"), method_);
  form->addRow(tr("Parent frame"), parent_);
  form->addRow(tr("Child frame"), child_);
  form->addRow(tr("File"), outputRow);

  preview_ = new QPlainTextEdit;
  preview_->setObjectName("exportPreview");
  preview_->setReadOnly(true);
  preview_->setLineWrapMode(QPlainTextEdit::NoWrap);
  preview_->setToolTip(tr("The file as it will be written"));
  QFont mono = QFontDatabase::systemFont(QFontDatabase::FixedFont);
  preview_->setFont(mono);
  banner_ = new QLabel;
  banner_->setObjectName("exportBanner");
  banner_->setWordWrap(true);
  banner_->setTextInteractionFlags(Qt::TextSelectableByMouse);

  auto* right = new QWidget;
  auto* rightLayout = new QVBoxLayout(right);
  rightLayout->setContentsMargins(0, 0, 0, 0);
  rightLayout->addLayout(form);
  rightLayout->addWidget(banner_);
  rightLayout->addWidget(preview_, 1);
  auto* split = new QSplitter;
  split->addWidget(formats_);
  split->addWidget(right);
  split->setStretchFactor(1, 1);

  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close);
  export_ = buttons->addButton(tr("Export"), QDialogButtonBox::AcceptRole);
  export_->setToolTip(tr("Write the file (the dialog stays open for the next format)"));
  copy_ = buttons->addButton(tr("Copy"), QDialogButtonBox::ActionRole);
  copy_->setToolTip(tr("Copy the preview to the clipboard"));
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(split, 1);
  layout->addWidget(buttons);
  resize(900, 520);

  connect(formats_, &QListWidget::currentRowChanged, this, [this] { formatChanged(); });
  connect(method_, &QComboBox::currentIndexChanged, this, [this] { updatePreview(); });
  connect(parent_, &QLineEdit::textChanged, this, [this] { updatePreview(); });
  connect(child_, &QLineEdit::textChanged, this, [this] { updatePreview(); });
  connect(output_, &QLineEdit::textEdited, this, [this] {
    outputEdited_ = true;
    updatePreview();
  });
  connect(browse, &QPushButton::clicked, this, [this] {
    const QString p = QFileDialog::getSaveFileName(this, tr("Export to"), output_->text());
    if (p.isEmpty()) return;
    outputEdited_ = true;
    output_->setText(p);
    updatePreview();
  });
  connect(export_, &QPushButton::clicked, this, [this] { exportNow(); });
  connect(copy_, &QPushButton::clicked, this,
          [this] { QGuiApplication::clipboard()->setText(preview_->toPlainText()); });
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  // The first format that needs no result when there is none.
  const bool solved = session_.result && session_.result->report;
  setFormat(solved ? ExportFormat::Ros2Launch : ExportFormat::PoseCsv);
}

void ExportDialog::buildMethods() {
  method_->clear();
  const handeye::HandEyeReport* r =
      session_.result && session_.result->report ? &*session_.result->report : nullptr;
  if (!r) {
    method_->addItem(tr("(not solved yet)"), QString());
    return;
  }
  const bool selected = r->selected >= 0 && r->selected < static_cast<int>(r->results.size());
  method_->addItem(
      selected ? tr("recommended: %1")
                     .arg(handeye::methodName(r->results[static_cast<size_t>(r->selected)].method))
               : tr("recommended (none passed)"),
      QString());
  for (const auto& m : r->results)
    if (m.ok)
      method_->addItem(handeye::methodName(m.method), QString(handeye::methodName(m.method)));
  if (session_.result->refinement)
    method_->addItem(tr("image refinement"), QStringLiteral("refinement"));
}

void ExportDialog::setFormat(ExportFormat f) {
  for (int k = 0; k < formats_->count(); ++k)
    if (formats_->item(k)->data(Qt::UserRole).toInt() == static_cast<int>(f))
      formats_->setCurrentRow(k);
}

void ExportDialog::setOutputPath(const QString& path) {
  outputEdited_ = true;
  output_->setText(path);
  updatePreview();
}

void ExportDialog::setMethod(const QString& method) {
  const int k = method_->findData(method);
  if (k >= 0) method_->setCurrentIndex(k);
}

session::ExportRequest ExportDialog::currentRequest() const {
  session::ExportRequest r;
  const QListWidgetItem* item = formats_->currentItem();
  if (item) r.format = static_cast<ExportFormat>(item->data(Qt::UserRole).toInt());
  r.output = output_->text().toStdString();
  r.method = method_->currentData().toString().toStdString();
  r.parent = parent_->text().trimmed().toStdString();
  r.child = child_->text().trimmed().toStdString();
  return r;
}

void ExportDialog::formatChanged() {
  const session::ExportRequest r = currentRequest();
  const session::ExportFormatInfo& info = session::exportFormatInfo(r.format);
  method_->setEnabled(info.needsResult && r.format != ExportFormat::Json);
  parent_->setEnabled(carriesFrames(r.format));
  child_->setEnabled(carriesFrames(r.format));
  if (!outputEdited_) {
    const QString key = info.needsResult && r.format != ExportFormat::Json
                            ? QString(handeye::frameNames(session_.setup).handEye)
                            : stem_ + "_" + info.name;
    output_->setText(QDir(folder_).filePath(key + info.extension));
  }
  updatePreview();
}

void ExportDialog::updatePreview() {
  auto out = session::renderExport(session_, currentRequest());
  export_->setEnabled(out.hasValue());
  copy_->setEnabled(out.hasValue());
  if (!out) {
    preview_->clear();
    banner_->setStyleSheet("color: #b00020;");
    banner_->setText(QString::fromStdString(out.status().message()));
    return;
  }
  QString text = QString::fromStdString(out->files.front().content);
  for (size_t k = 1; k < out->files.size(); ++k)
    text += tr("\n(and %1, %2 bytes)")
                .arg(QString::fromStdString(out->files[k].path))
                .arg(out->files[k].content.size());
  preview_->setPlainText(text);
  banner_->setStyleSheet({});
  banner_->setText(
      out->transformKey.empty()
          ? tr("The session's samples; no result needed.")
          : tr("%1 (the %2's pose in %3) of %4%5.")
                .arg(QString::fromStdString(out->transformKey), child_->text().trimmed(),
                     parent_->text().trimmed(), QString::fromStdString(out->method),
                     out->uncertainty.empty() ? QString()
                                              : ", " + QString::fromStdString(out->uncertainty)));
}

QString ExportDialog::preview() const { return preview_->toPlainText(); }
QString ExportDialog::banner() const { return banner_->text(); }

bool ExportDialog::exportNow() {
  auto out = session::exportSession(session_, currentRequest());
  if (!out) {
    banner_->setStyleSheet("color: #b00020;");
    banner_->setText(QString::fromStdString(out.status().message()));
    return false;
  }
  QStringList paths;
  for (const auto& f : out->files) paths << QString::fromStdString(f.path);
  const QString summary = tr("Wrote %1").arg(paths.join(tr(" and ")));
  banner_->setStyleSheet("color: #1b5e20;");
  banner_->setText(summary);
  emit exported(summary);
  return true;
}

}  // namespace hew::gui
