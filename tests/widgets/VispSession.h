#pragma once
// The real ViSP Franka eye-in-hand set of ../shared/datasets, imported by the command line
// into a session file for the widget tests (HEW_SOURCE_DIR, HEW_WORKBENCH_EXE: CMake).
#include <QFileInfo>
#include <QProcess>
#include <QString>
#include <QStringList>

namespace hew::testdata {

inline QString vispDataset() {
  return QStringLiteral(HEW_SOURCE_DIR "/../shared/datasets/visp-franka-eye-in-hand");
}

inline bool vispDatasetPresent() { return QFileInfo::exists(vispDataset()); }

// `import visp` of the set (its 9×6 chessboard of 23.6 mm squares) into `file`: the exit code.
inline int importVispSession(const QString& file) {
  return QProcess::execute(
      HEW_WORKBENCH_EXE,
      {"import", "visp", vispDataset(), "--setup", "eye-in-hand", "--target", "chessboard",
       "--cols", "9", "--rows", "6", "--square", "0.0236", "-o", file});
}

}  // namespace hew::testdata
