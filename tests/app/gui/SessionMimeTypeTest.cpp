// The session MIME type of resources/mime/handeye-workbench.xml, read by Qt's own MIME database
// from a private XDG_DATA_HOME (the way a file manager or the GUI's Open dialog resolves it
// once the package is installed): session.json by name, a session by its content where the
// name says nothing, other JSON stays application/json; the desktop entry opens the type.
#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QMimeDatabase>
#include <QTemporaryDir>
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace {

constexpr const char* kSessionType = "application/x-handeye-workbench-session";

QString sourcePath(const char* relative) {
  return QDir(QStringLiteral(HEW_SOURCE_DIR)).filePath(QString::fromUtf8(relative));
}

std::string readText(const QString& path) {
  std::ifstream f(path.toStdString());
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

class SessionMimeType : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // Before the first QMimeDatabase: Qt reads the XDG directories when it builds its providers.
    dataHome_ = new QTemporaryDir();
    ASSERT_TRUE(dataHome_->isValid());
    const QString packages = dataHome_->filePath("mime/packages");
    ASSERT_TRUE(QDir().mkpath(packages));
    ASSERT_TRUE(QFile::copy(sourcePath("resources/mime/handeye-workbench.xml"),
                            packages + "/handeye-workbench.xml"));
    ::setenv("XDG_DATA_HOME", dataHome_->path().toLocal8Bit().constData(), 1);
  }
  static void TearDownTestSuite() {
    delete dataHome_;
    dataHome_ = nullptr;
  }
  QTemporaryDir files_;
  static QTemporaryDir* dataHome_;
};

QTemporaryDir* SessionMimeType::dataHome_ = nullptr;

TEST_F(SessionMimeType, IsAJsonSubtypeMatchedByNameAndContent) {
  const QMimeDatabase db;
  const QMimeType type = db.mimeTypeForName(kSessionType);
  ASSERT_TRUE(type.isValid()) << "the MIME package was not read";
  EXPECT_TRUE(type.inherits("application/json"));
  EXPECT_FALSE(type.comment().isEmpty());

  const QString sample = sourcePath("projects/synthetic-eye-in-hand/session.json");
  EXPECT_EQ(db.mimeTypeForFile(sample).name().toStdString(), kSessionType);
  // By content: a copy with no name to go by, and the content of another name on request.
  // (cell3.json by name alone is application/json: shared-mime-info takes a single glob
  // match without reading the file.)
  const QString unnamed = files_.filePath("cell3");
  ASSERT_TRUE(QFile::copy(sample, unnamed));
  EXPECT_EQ(db.mimeTypeForFile(unnamed).name().toStdString(), kSessionType);
  const QString renamed = files_.filePath("cell3.json");
  ASSERT_TRUE(QFile::copy(sample, renamed));
  EXPECT_EQ(db.mimeTypeForFile(renamed, QMimeDatabase::MatchContent).name().toStdString(),
            kSessionType);
  // Other JSON (a result, a different format) is not a session.
  const QString other = files_.filePath("result.json");
  {
    QFile f(other);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write("{\n \"format\": \"something-else\",\n \"results\": []\n}\n");
  }
  EXPECT_EQ(db.mimeTypeForFile(other).name().toStdString(), "application/json");
  EXPECT_NE(db.mimeTypeForFile(other, QMimeDatabase::MatchContent).name().toStdString(),
            kSessionType);
}

TEST_F(SessionMimeType, TheDesktopEntryOpensIt) {
  const std::string entry = readText(sourcePath("resources/handeye-workbench.desktop"));
  EXPECT_NE(entry.find(std::string("\nMimeType=") + kSessionType + ";"), std::string::npos)
      << entry;
  EXPECT_EQ(entry.find("application/json"), std::string::npos) << entry;
  // %f: the file manager passes the session, `--gui FILE` opens it (app/gui/GuiMain.cpp).
  EXPECT_NE(entry.find("\nExec=handeye-workbench --gui %f\n"), std::string::npos) << entry;
  const std::string metainfo =
      readText(sourcePath("packaging/io.github.handeye_workbench.metainfo.xml"));
  EXPECT_NE(metainfo.find(std::string("<mediatype>") + kSessionType + "</mediatype>"),
            std::string::npos);
}

}  // namespace

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
