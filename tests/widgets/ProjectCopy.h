#pragma once
// For the widget tests: a writable copy of a project with images (the source tree may be
// read-only, as shared/ is in CI).
#include <QDir>
#include <QFile>
#include <QString>
#include <QTemporaryDir>

namespace hew::testdata {

inline bool copyProject(const QString& src, const QTemporaryDir& dir) {
  QDir().mkpath(dir.filePath("images"));
  for (const QString& f : QDir(src + "/images").entryList(QDir::Files))
    if (!QFile::copy(src + "/images/" + f, dir.filePath("images/" + f))) return false;
  if (!QFile::copy(src + "/session.json", dir.filePath("session.json"))) return false;
  return QFile::setPermissions(dir.filePath("session.json"), QFile::ReadOwner | QFile::WriteOwner);
}

}  // namespace hew::testdata
