// The calibration controller (core/jobs): the whole pipeline on a rendered session with a
// hidden truth, a stop that is honoured, and the prepare step alone.
#include "../handeye/SyntheticScene.h"
#include "HandEyeProtocol.h"
#include "RigidMatchers.h"
#include "jobs/Calibration.h"
#include "jobs/Report.h"
#include "session/SessionJson.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <random>
#include <thread>
#include <unistd.h>

namespace hew::jobs {
namespace {

namespace fs = std::filesystem;

fs::path copyProject(const std::string& name) {
  const fs::path src = fs::path(HEW_SOURCE_DIR) / "projects" / name;
  const fs::path dst =
      fs::temp_directory_path() / ("hew-jobs-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dst);
  fs::copy(src, dst, fs::copy_options::recursive);
  for (const auto& e : fs::recursive_directory_iterator(dst))
    fs::permissions(e.path(), fs::perms::owner_write, fs::perm_options::add);
  return dst;
}

geometry::Rigid3 truthOf(const fs::path& dir) {
  std::ifstream f(dir / "ground_truth.json");
  const auto j = nlohmann::json::parse(f);
  auto t = session::rigidFromJson16(j.at("gripper_from_camera"), "truth");
  EXPECT_TRUE(t.hasValue());
  return *t;
}

// Records what was reported, thread-safe.
class Recorder final : public ProgressSink {
 public:
  void report(double fraction, const std::string& message) override {
    std::lock_guard lock(mutex_);
    fractions.push_back(fraction);
    messages.push_back(message);
  }
  std::vector<double> fractions;
  std::vector<std::string> messages;

 private:
  std::mutex mutex_;
};

// A session of given poses, every sample usable.
session::Session sessionOfPoses(const std::vector<handeye::PoseSample>& samples) {
  session::Session s;
  for (const auto& p : samples) {
    session::Sample x;
    x.id = p.id;
    x.baseFromGripper = p.baseFromGripper;
    x.state = session::SampleState::Detected;
    x.pose = session::SamplePose{p.cameraFromTarget, "given"};
    s.samples.push_back(x);
  }
  return s;
}

TEST(CalibrationJob, RunsThePipelineOnARenderedSession) {
  const fs::path dir = copyProject("synthetic-eye-in-hand");
  auto s = session::loadSession((dir / "session.json").string());
  ASSERT_TRUE(s.hasValue()) << s.status().toString();
  ASSERT_TRUE(needsPreparation(*s));
  Recorder progress;
  auto outcome = runCalibration(*s, (dir / "session.json").string(), CalibrationOptions{}, progress,
                                StopToken());
  ASSERT_TRUE(outcome.hasValue()) << outcome.status().toString();
  EXPECT_FALSE(needsPreparation(*s));  // detections and poses are in the session now
  const auto& r = outcome->result;
  ASSERT_TRUE(r.report.has_value());
  ASSERT_GE(r.report->selected, 0);
  // Measured 0.66 mm / 0.02° for this session (README); bounds a few times that.
  EXPECT_RIGID_NEAR(r.report->results[static_cast<size_t>(r.report->selected)].handEye,
                    truthOf(dir), 0.2, 0.003);
  ASSERT_TRUE(r.refinement.has_value())
      << r.refinementError;  // the session has images, a target and intrinsics
  EXPECT_LT(r.refinement->rmsAfterPx, r.refinement->rmsBeforePx + 1e-9);
  EXPECT_EQ(r.assessment.samples.size(), s->samples.size());
  // Progress moves forward and ends at 1.
  ASSERT_FALSE(progress.fractions.empty());
  EXPECT_DOUBLE_EQ(progress.fractions.back(), 1.0);
  for (size_t i = 1; i < progress.fractions.size(); ++i)
    EXPECT_GE(progress.fractions[i], progress.fractions[i - 1] - 1e-12) << progress.messages[i];
  // The report writes both files.
  ReportContent content;
  content.sessionLabel = "synthetic";
  ASSERT_TRUE(writeReport((dir / "report").string(), *s, r, content).isOk());
  EXPECT_TRUE(fs::exists(dir / "report" / "report.html"));
  EXPECT_TRUE(fs::exists(dir / "report" / "result.json"));
  // The renderer line appears only when the caller drew figures, as the caller names it.
  EXPECT_EQ(reportHtml(*s, r, content).find("GL renderer"), std::string::npos);
  content.glRenderer = "llvmpipe <LLVM> via EGL surfaceless";
  EXPECT_NE(
      reportHtml(*s, r, content)
          .find("Figures drawn by the GL renderer: llvmpipe &lt;LLVM&gt; via EGL surfaceless."),
      std::string::npos);
  fs::remove_all(dir);
}

TEST(CalibrationJob, AStopEndsTheSolveWithCancelled) {
  // 400 samples, all pairs: 79 800 motions, seconds of work; the stop comes at once.
  std::mt19937 rng(5);
  const auto scene = synth::makeScene(rng, 400, synth::randomRigid(rng, 3.0, 0.1));
  session::Session s = sessionOfPoses(scene.samples);
  s.settings.motions = handeye::MotionSet::AllPairs;
  StopSource stop;
  std::thread stopper([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    stop.requestStop();
  });
  NullProgress progress;
  auto r = solveSession(s, s.settings, progress, stop.token());
  stopper.join();
  ASSERT_FALSE(r.hasValue());
  EXPECT_EQ(r.status().code(), StatusCode::Cancelled);
}

TEST(CalibrationJob, BadSettingsAreRefusedBeforeAnyWork) {
  session::Session s;
  CalibrationOptions o;
  o.settings = session::CalibrationSettings{};
  o.settings->maxRotationResidualDeg = -1;
  NullProgress progress;
  auto r = runCalibration(s, "", o, progress, StopToken());
  ASSERT_FALSE(r.hasValue());
  EXPECT_EQ(r.status().code(), StatusCode::InvalidInput);
  EXPECT_NE(r.status().message().find("max_rotation_residual_deg"), std::string::npos);
}

TEST(CalibrationJob, DegenerateDataIsAResultWithAVerdict) {
  std::mt19937 rng(3);
  session::Session s;
  const geometry::Rigid3 x = synth::randomRigid(rng, 3.0, 0.1);
  const geometry::Rigid3 baseFromTarget = synth::randomRigid(rng, 3.0, 0.5);
  for (int i = 0; i < 6; ++i) {  // every motion about the base z axis (a turntable)
    session::Sample smp;
    smp.id = "p" + std::to_string(i);
    smp.baseFromGripper =
        geometry::Rigid3(geometry::rotationFromAxisAngle(Eigen::Vector3d::UnitZ(), 0.4 * i),
                         Eigen::Vector3d(0.5, 0, 0.3));
    smp.state = session::SampleState::Detected;
    smp.pose = session::SamplePose{(smp.baseFromGripper * x).inverse() * baseFromTarget, "given"};
    s.samples.push_back(smp);
  }
  NullProgress progress;
  auto r = solveSession(s, s.settings, progress, StopToken());
  ASSERT_TRUE(r.hasValue()) << r.status().toString();
  EXPECT_FALSE(r->report.has_value());
  EXPECT_TRUE(r->degenerate);
  EXPECT_EQ(r->assessment.verdict.exitCode, 1);
  EXPECT_NE(r->assessment.verdict.text.find("axis"), std::string::npos)
      << r->assessment.verdict.text;
}

}  // namespace
}  // namespace hew::jobs

namespace hew::jobs {
namespace {

// Issue 12: two corrupted samples (robot pose off by 5° and 20 mm) injected into synthetic sets
// are excluded automatically with their reason, and the result is the clean set's.
TEST(CalibrationJob, InjectedCorruptedSamplesAreExcludedAndTheResultIsTheCleanOne) {
  struct Case {
    double sigmaRotation, sigmaTranslation;
    int n;
  };
  for (const Case c : {Case{0.001, 0.0005, 15}, Case{0.01, 0.002, 30}}) {
    for (unsigned seed = 1; seed <= 5; ++seed) {
      const auto scene = protocol::makeScene(seed, c.n, c.sigmaRotation, c.sigmaTranslation);
      auto samples = scene.samples;
      const session::Session clean = sessionOfPoses(samples);
      for (size_t k : {size_t{3}, size_t{9}}) {
        handeye::PoseSample bad = samples[k];
        bad.id = "corrupted-" + std::to_string(k);
        bad.baseFromGripper = geometry::Rigid3(
            bad.baseFromGripper.rotation() *
                geometry::rotationFromAxisAngle(Eigen::Vector3d(0, 1, 1).normalized(),
                                                5.0 * M_PI / 180.0),
            bad.baseFromGripper.translation() + Eigen::Vector3d(0.0, 0.012, 0.016));
        samples.push_back(bad);
      }
      const session::Session corrupted = sessionOfPoses(samples);
      NullProgress progress;
      auto a = solveSession(clean, clean.settings, progress, StopToken());
      auto b = solveSession(corrupted, corrupted.settings, progress, StopToken());
      ASSERT_TRUE(a && b);
      ASSERT_TRUE(a->report && b->report);
      SCOPED_TRACE("noise " + std::to_string(c.sigmaRotation) + " seed " + std::to_string(seed));
      EXPECT_TRUE(a->outliers.empty())
          << a->outliers.front().id << ": " << a->outliers.front().reason;
      ASSERT_EQ(b->outliers.size(), 2u);
      EXPECT_EQ(b->outliers[0].id, "corrupted-3");
      EXPECT_EQ(b->outliers[1].id, "corrupted-9");
      EXPECT_NE(b->outliers[0].reason.find("σ of the estimated noise"), std::string::npos);
      EXPECT_EQ(b->assessment.verdict.outliers.size(), 2u);
      const auto& x = a->report->results[static_cast<size_t>(a->report->selected)].handEye;
      const auto& y = b->report->results[static_cast<size_t>(b->report->selected)].handEye;
      EXPECT_RIGID_NEAR(x, y, 1e-7, 1e-9);
    }
  }
}

}  // namespace
}  // namespace hew::jobs
