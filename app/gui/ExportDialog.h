#pragma once
// File ▸ Export…: every format of the core exporter (session/SessionExporter.h) in one dialog,
// with the method and the frame names, a preview of the file as it will be written, and an
// in-place banner for what cannot be exported and why. It stays open after an export, so that
// several formats can be written one after the other; the `export` command writes the same
// bytes for the same session.

#include "session/Session.h"
#include "session/SessionExporter.h"

#include <QDialog>

class QComboBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QPlainTextEdit;
class QPushButton;

namespace hew::gui {

class ExportDialog : public QDialog {
  Q_OBJECT
 public:
  // `session` is copied: the dialog exports the document as it was when it opened.
  // `sessionFile` ("" when unsaved) gives the default folder and file names.
  ExportDialog(const session::Session& session, const QString& sessionFile,
               QWidget* parent = nullptr);

  void setFormat(session::ExportFormat f);
  void setOutputPath(const QString& path);
  void setMethod(const QString& method);  // "" recommended, a method name, "refinement"
  session::ExportRequest currentRequest() const;
  QString preview() const;
  QString banner() const;
  // Writes the current request; false (and the banner says why) when refused.
  bool exportNow();

 signals:
  void exported(const QString& summary);

 private:
  void buildMethods();
  void formatChanged();
  void updatePreview();

  session::Session session_;
  QString folder_, stem_;
  QListWidget* formats_ = nullptr;
  QComboBox* method_ = nullptr;
  QLineEdit *parent_ = nullptr, *child_ = nullptr, *output_ = nullptr;
  QPlainTextEdit* preview_ = nullptr;
  QLabel* banner_ = nullptr;
  QPushButton *export_ = nullptr, *copy_ = nullptr;
  bool outputEdited_ = false;
};

}  // namespace hew::gui
