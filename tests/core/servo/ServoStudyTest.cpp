// `study servo` in its quick form: every table is written and the thesis' claims are judged.
#include "servo/ServoStudy.h"

#include <gtest/gtest.h>

using namespace hew;
using namespace hew::servo;

TEST(ServoStudy, QuickStudyWritesEveryTableAndJudgesTheClaims) {
  NullProgress quiet;
  auto t = runServoStudy(ServoStudyOptions::quick(), quiet, StopToken());
  ASSERT_TRUE(t.hasValue()) << t.status().toString();
  EXPECT_EQ(t->runs.size(), 36u);
  EXPECT_EQ(std::count(t->experimentsCsv.begin(), t->experimentsCsv.end(), '\n'), 37);
  EXPECT_EQ(std::count(t->depthSweepCsv.begin(), t->depthSweepCsv.end(), '\n'), 4);
  EXPECT_NE(t->summaryMarkdown.find("1. *Variable J"), std::string::npos);
  EXPECT_NE(t->summaryMarkdown.find("4. *A constant J"), std::string::npos);
  for (const auto& r : t->runs)
    if (r.errorCase == 'a')
      EXPECT_TRUE(r.converged) << r.experiment << " " << jacobianModeName(r.jacobian);
}
