// Review D3 (label slow): 10,000 noisy sets whose motions do not determine X well — rotations
// all about one axis, about two axes 3–6° apart, chains of 0.1–1° steps — at 0.05° / 0.5 mm
// pose noise (robot and camera), fixed seeds. None may be accepted with an X more than 1° off.
// Accepted: the solve succeeds and returns its recommended result. The trials run the core's
// default pipeline (its methods, the leave-one-out validation that picks the recommended
// result); every other method's result is counted too, and every 20th trial also runs
// robot-world AX = ZB, whose degeneracy check is the same.
// A control class (good two-axis sets) must still be solved.
#include "DegeneracyScenes.h"
#include "handeye/HandEye.h"
#include "handeye/RobotWorld.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <map>

namespace hew::degeneracy {
namespace {

using handeye::HandEyeOptions;

struct Counts {
  int trials = 0, accepted = 0, refused = 0, wrongSelected = 0, wrongAnyMethod = 0;
  int robotWorldAccepted = 0, robotWorldWrong = 0;
  double worstSelectedDeg = 0.0;
  std::map<std::string, int> reasons;  // first words of the refusal
};

std::string reasonKey(const std::string& m) {
  for (const char* k :
       {"the rotations are all about one axis", "the rotation axes are nearly parallel",
        "rotation angles too small", "only "})
    if (m.rfind(k, 0) == 0) return k;
  return m.substr(0, 40);
}

void runTrial(std::mt19937& rng, SceneClass c, int trial, Counts& n) {
  std::uniform_int_distribution<int> count(6, 12);
  const Scene s = makeScene(rng, c, count(rng), 0.05, 0.0005);
  const HandEyeOptions o;  // the default pipeline: its methods, validation and selection
  ++n.trials;
  const auto r = handeye::solveHandEye(s.samples, o);
  if (!r) {
    ++n.refused;
    ++n.reasons[reasonKey(r.status().message())];
    return;
  }
  if (r->selected < 0) {
    ++n.refused;
    ++n.reasons["no result"];
    return;
  }
  ++n.accepted;
  const double err =
      rotationErrorDeg(r->results[static_cast<size_t>(r->selected)].handEye, s.gripperFromCamera);
  n.worstSelectedDeg = std::max(n.worstSelectedDeg, err);
  if (err > 1.0) ++n.wrongSelected;
  for (const auto& m : r->results)
    if (m.ok && rotationErrorDeg(m.handEye, s.gripperFromCamera) > 1.0) {
      ++n.wrongAnyMethod;
      break;
    }
  if (trial % 20 != 0) return;
  handeye::RobotWorldOptions rw;
  rw.handEye = o;
  const auto w = handeye::solveRobotWorld(s.samples, rw);
  if (!w || w->selected < 0) return;
  ++n.robotWorldAccepted;
  if (rotationErrorDeg(w->results[static_cast<size_t>(w->selected)].handEye, s.gripperFromCamera) >
      1.0)
    ++n.robotWorldWrong;
}

void print(const char* name, const Counts& n) {
  std::printf(
      "%-16s trials %5d  accepted %5d  refused %5d  wrong>1° selected %d, any method %d  "
      "worst selected %.3f°  robot-world accepted %d wrong %d\n",
      name, n.trials, n.accepted, n.refused, n.wrongSelected, n.wrongAnyMethod, n.worstSelectedDeg,
      n.robotWorldAccepted, n.robotWorldWrong);
  for (const auto& [k, v] : n.reasons) std::printf("    refused %5d: %s...\n", v, k.c_str());
}

TEST(DegeneracyStudy, NoisyIllDeterminedSetsAreNeverAcceptedWrong) {
  const auto start = std::chrono::steady_clock::now();
  const std::pair<const char*, SceneClass> classes[] = {
      {"one-axis", SceneClass::OneAxis},
      {"nearly-parallel", SceneClass::NearlyParallel},
      {"small-angles", SceneClass::SmallAngles}};
  const int perClass[] = {3400, 3300, 3300};  // 10,000 in all
  int total = 0;
  for (size_t k = 0; k < 3; ++k) {
    std::mt19937 rng(static_cast<unsigned>(1000 + k));
    Counts n;
    for (int t = 0; t < perClass[k]; ++t) runTrial(rng, classes[k].second, t, n);
    print(classes[k].first, n);
    total += n.trials;
    EXPECT_EQ(n.wrongSelected, 0) << classes[k].first;
    EXPECT_EQ(n.robotWorldWrong, 0) << classes[k].first;
  }
  EXPECT_EQ(total, 10000);
  // The control: genuine two-axis sets (axes 30–90° apart) at the same noise are solved.
  std::mt19937 rng(7);
  Counts good;
  for (int t = 0; t < 500; ++t) runTrial(rng, SceneClass::GoodTwoAxes, t, good);
  print("good-two-axes", good);
  EXPECT_EQ(good.wrongSelected, 0);
  EXPECT_GE(good.accepted, 495);
  std::printf("%.1f s\n",
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
}

}  // namespace
}  // namespace hew::degeneracy
