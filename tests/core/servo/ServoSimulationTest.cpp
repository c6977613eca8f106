// servo::ServoSimulation, the one servo that `servo --sim` and the GUI's servo page drive:
// the same run as the study's simulateServo on the §5.7 protocol, every image recorded with
// the arm's true pose, a stop request honoured before the next image, bad options refused.
#include "servo/ServoScenario.h"
#include "servo/ServoSimulation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

using namespace hew;
using namespace hew::servo;

namespace {

TEST(ServoSimulation, RunsTheStudysServoAndRecordsEveryImage) {
  for (ErrorCase c : {ErrorCase::A, ErrorCase::F}) {
    ServoSimOptions o;
    o.errorCase = c;
    auto sim = ServoSimulation::create(o);
    ASSERT_TRUE(sim.hasValue()) << sim.status().toString();
    std::vector<int> seen;
    NullProgress quiet;
    ASSERT_TRUE((*sim)
                    ->run(quiet, StopToken(),
                          [&](const ServoSimStep& s) { seen.push_back(s.state.iteration); })
                    .isOk());
    auto study = simulateServo(ServoSetup{}, o.goalCameraFromGripper, perturbationFor(c), o.servo,
                               quiet, StopToken());
    ASSERT_TRUE(study.hasValue()) << study.status().toString();
    EXPECT_TRUE((*sim)->converged());
    EXPECT_EQ((*sim)->stopReason(), "converged");
    EXPECT_EQ((*sim)->iterations(), study->run.iterations);
    EXPECT_NEAR((*sim)->finalErrorPx(), study->run.finalErrorPx, 1e-9);
    EXPECT_LT((*sim)->finalErrorPx(), o.servo.tolerancePx);
    const auto& steps = (*sim)->steps();
    ASSERT_EQ(seen.size(), steps.size());
    ASSERT_EQ(steps.size(), study->trueCameraFromGripper.size());
    EXPECT_LT(
        (steps.front().trueCameraFromGripper.matrix() - o.startCameraFromGripper.matrix()).norm(),
        1e-12);
    for (size_t k = 0; k < steps.size(); ++k) {
      EXPECT_EQ(steps[k].state.iteration, static_cast<int>(k));
      EXPECT_LT((steps[k].trueCameraFromGripper.matrix() - study->trueCameraFromGripper[k].matrix())
                    .norm(),
                1e-9);
    }
    ASSERT_EQ((*sim)->goalPx().size(), study->goalPx.size());
  }
}

TEST(ServoSimulation, StopsBeforeTheNextImage) {
  auto sim = ServoSimulation::create({});
  ASSERT_TRUE(sim.hasValue());
  StopSource stop;
  stop.requestStop();
  NullProgress quiet;
  const Status st = (*sim)->run(quiet, stop.token());
  EXPECT_EQ(st.code(), StatusCode::Cancelled);
  EXPECT_TRUE((*sim)->steps().empty());
  EXPECT_FALSE((*sim)->converged());
  EXPECT_EQ((*sim)->finalErrorPx(), -1.0);
}

TEST(ServoSimulation, RefusesBadOptionsAndPrintsTwistsWhenAsked) {
  ServoSimOptions bad;
  bad.servo.gain = 0;
  auto refused = ServoSimulation::create(bad);
  ASSERT_FALSE(refused.hasValue());
  EXPECT_EQ(refused.status().code(), StatusCode::InvalidInput);

  std::ostringstream twists;
  ServoSimOptions o;
  o.twistStream = &twists;
  auto sim = ServoSimulation::create(o);
  ASSERT_TRUE(sim.hasValue());
  NullProgress quiet;
  ASSERT_TRUE((*sim)->run(quiet, StopToken()).isOk());
  // One JSON line per command sent.
  const std::string text = twists.str();
  EXPECT_EQ(static_cast<int>(std::count(text.begin(), text.end(), '\n')), (*sim)->iterations());
}

}  // namespace
