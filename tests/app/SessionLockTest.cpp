// Two processes on one session (review D4): while one holds the session's lock (here this
// test process, as a running `calibrate` or the GUI's save would), `calibrate` and `detect`
// refuse with "in use by another process" and leave the file as it was.
#include "CliTestSupport.h"
#include "session/AtomicFile.h"

#include <gtest/gtest.h>

using namespace hew;
using namespace hew::testcli;

TEST(SessionLock, ASessionInUseIsRefusedAndLeftAsItWas) {
  const fs::path dir = tempDir("lock", "inuse");
  const std::string sample = std::string(HEW_SOURCE_DIR) + "/projects/sample-eye-in-hand/";
  const std::string session = (dir / "s.json").string();
  ASSERT_EQ(run("import csv --robot-poses " + sample + "robot_poses.csv --camera-poses " + sample +
                "camera_poses.csv -o " + session),
            0);
  const std::string before = readText(session);
  {
    auto lock = session::FileLock::acquire(session);
    ASSERT_TRUE(lock);
    for (const std::string cmd : {"calibrate ", "detect "}) {
      const fs::path log = dir / "log.txt";
      EXPECT_EQ(run(cmd + session, log.string()), 2) << cmd;
      const std::string text = readText(log);
      EXPECT_NE(text.find("is in use by another process (pid "), std::string::npos) << text;
      EXPECT_EQ(readText(session), before);
    }
  }
  EXPECT_EQ(run("calibrate " + session), 0);
  EXPECT_FALSE(fs::exists(dir / ".s.json.lock"));
}
