// Review D3, fast: motions that do not determine X are refused with the cause, for AX = XB
// and AX = ZB, even when noisy small motions make the unweighted axes look spread; good
// noisy two-axis sets still solve.
#include "DegeneracyScenes.h"
#include "handeye/HandEye.h"
#include "handeye/RobotWorld.h"

#include <gtest/gtest.h>

namespace hew::degeneracy {
namespace {

using handeye::HandEyeOptions;
using handeye::PoseSample;

// python3 ../shared/reviews/repro/one_axis_noisy.py 5: id, tx ty tz (m), qx qy qz qw of
// base_from_gripper, then of camera_from_target.
constexpr double kOneAxisSeed5[10][14] = {
    {0.51861098135458961, -0.21643366398427871, 0.44836915897514218, 2.3852845153683862e-05,
     1.0366274694715678e-05, 0.3767764076401548, 0.92630423618234747, -0.012116628442033459,
     0.49778674611141921, -0.56951217434697299, -0.97423000809561322, 0.00072393319956787249,
     0.16029319766669375, 0.15868666619640845},
    {0.57662105382664508, 0.11449700392592971, 0.58677122775498769, 5.2595966985893397e-05,
     -0.00036385050061618797, 0.68850607247198525, 0.72523048268511092, -0.28360648528151883,
     0.18334249481812018, -0.68279233972917597, -0.91953918409432689, 0.33317785200162808,
     0.20821835750413842, 0.0092370692862971272},
    {0.52788355590509517, -0.010729154482450699, 0.32643640797529483, -0.00034180710148175655,
     0.00058955860936623337, 0.80071521536891799, 0.59904480589122788, -0.064176196545929529,
     0.060275428784467067, -0.54641479278964411, 0.85249939524957286, -0.47057505069269073,
     -0.21988908617141001, 0.058759616637504015},
    {0.21818041547561928, -0.19170989752251769, 0.58246011279492582, 0.00072379113055607745,
     -0.00011325530335438928, 0.98386911603231064, 0.17888830542390188, -0.46571719869378586,
     -0.30724480164940882, -0.74100646549601246, 0.5520705883493513, -0.76934651578000002,
     -0.22032540370216988, 0.23405281587763713},
    {0.21442827851603508, 0.26803786704953791, 0.23618420367483528, 0.00010939791540329754,
     0.00058938850407375305, 0.68456708260149013, 0.72894962107938022, -0.1169443714593566,
     -0.28998524897592248, -0.52831488480842559, -0.92129503614525776, 0.3286634636561962,
     0.2074950927001411, 0.011898341774391386},
    {0.59889590531921555, -0.20385949159044345, 0.21890009071417452, 8.6089130063199084e-05,
     -0.0005319315313094742, 0.97030918440892666, 0.24186731132832179, 0.021343914871535384,
     -0.121981105832006, -0.53517313377891063, 0.60200894095634749, -0.73659959158881805,
     -0.22333723753897486, 0.2124305886831343},
    {0.5351410119815736, -0.22191748744903861, 0.49277939971936463, 0.00024344319403419616,
     0.00056544646577094692, -0.99584655652417853, 0.091045356084985818, -0.37305152408822551,
     -0.17558280482021033, -0.64136163544110592, 0.31440950160168879, -0.87289408865166285,
     -0.20027036203963561, 0.31479256247261345},
    {0.38157595466465305, -0.0081732102687629721, 0.49284408235829713, -0.00036178174938228321,
     8.5687936057937618e-06, -0.10799067996407681, 0.99415184055627936, -0.15196280115995839,
     0.50502322220071849, -0.53170262252589628, -0.84161495460007363, -0.43078065273073735,
     0.064905712555545253, 0.31921708272592969},
    {0.51211340486753276, 0.22046084659325926, 0.34405614676672408, -0.00069278289198111936,
     -0.00029641086532656105, 0.98416939792378511, 0.17722874592683291, -0.35609326001147051,
     0.094905125552947375, -0.36720690527123395, 0.54897177437658973, -0.77136427450938971,
     -0.2208640862472144, 0.23419266076161485},
    {0.57896522260816141, 0.088919137168296927, 0.43247686514333594, 0.00050676427830847451,
     -0.00021142709997846499, 0.45111514306082312, 0.89246558823842648, -0.16877692907025177,
     0.2128357758990852, -0.55479982798631089, -0.97387505744036473, 0.076231606517899952,
     0.1723213784896824, 0.12673380440372725},
};

std::vector<PoseSample> seed5Samples() {
  std::vector<PoseSample> out;
  for (int i = 0; i < 10; ++i) {
    const double* v = kOneAxisSeed5[i];
    const Eigen::Quaterniond qr(v[6], v[3], v[4], v[5]), qc(v[13], v[10], v[11], v[12]);
    out.push_back({"s" + std::to_string(i),
                   Rigid3(qr.normalized().toRotationMatrix(), Eigen::Vector3d(v[0], v[1], v[2])),
                   Rigid3(qc.normalized().toRotationMatrix(), Eigen::Vector3d(v[7], v[8], v[9]))});
  }
  return out;
}

void expectOneAxisRefusal(const Status& st) {
  EXPECT_EQ(st.code(), StatusCode::Degenerate) << st.toString();
  EXPECT_NE(st.message().find("the rotations are all about one axis (SCARA / turntable?)"),
            std::string::npos)
      << st.message();
  EXPECT_NE(st.message().find("not determined"), std::string::npos) << st.message();
  EXPECT_NE(st.message().find("rotate the gripper about a different axis"), std::string::npos);
}

// Before the fix: exit 0 with X 47–66° off and t_z = −7.04 m (review D3).
TEST(Degeneracy, TheReviewsOneAxisSeed5IsRefusedWithTheCause) {
  const auto r = handeye::solveHandEye(seed5Samples(), HandEyeOptions{});
  ASSERT_FALSE(r) << "accepted; selected " << (r ? r->selected : -1);
  expectOneAxisRefusal(r.status());
  // The part of X that is determined: the robot's z axis maps onto the camera's common axis.
  EXPECT_NE(r.status().message().find("gripper axis (0.00, 0.00, 1.00)"), std::string::npos)
      << r.status().message();
}

TEST(Degeneracy, RobotWorldRefusesTheSameSet) {
  const auto r = handeye::solveRobotWorld(seed5Samples(), handeye::RobotWorldOptions{});
  ASSERT_FALSE(r);
  expectOneAxisRefusal(r.status());
}

// One axis with small noisy motions among the large ones: the largest angle between the
// unweighted axes opens to several degrees, the weighted axes do not.
TEST(Degeneracy, OneAxisWithSmallNoisyMotionsIsRefused) {
  std::mt19937 rng(11);
  int refused = 0, openedUnweighted = 0;
  for (int t = 0; t < 20; ++t) {
    const Scene s = makeScene(rng, SceneClass::OneAxis, 10, 0.05, 0.0005, true);
    const auto r = handeye::solveHandEye(s.samples, HandEyeOptions{});
    if (!r) {
      ++refused;
      expectOneAxisRefusal(r.status());
    }
    handeye::HandEyeOptions o;
    o.methods = {handeye::Method::TsaiLenz};
    o.maxRotationSigmaDeg = 1e9;  // the unweighted test alone, as before the fix
    o.minAxisSpreadDeg = 0.0;
    o.singleAxisSpreadOverNoise = 0.0;
    const auto before = handeye::solveHandEye(s.samples, o);
    if (before && before->diagnostics.largestAxisSpreadDeg > 2.0) ++openedUnweighted;
  }
  EXPECT_EQ(refused, 20);
  EXPECT_GT(openedUnweighted, 10);  // the old test (largest angle ≥ 2°) would have passed them
}

TEST(Degeneracy, NearlyParallelAxesAreRefusedAndReportTheUncertainty) {
  std::mt19937 rng(12);
  for (int t = 0; t < 10; ++t) {
    const Scene s = makeScene(rng, SceneClass::NearlyParallel, 10, 0.05, 0.0005);
    const auto r = handeye::solveHandEye(s.samples, HandEyeOptions{});
    if (r) {
      // Accepted only when the data do determine X.
      EXPECT_LT(rotationErrorDeg(r->results[static_cast<size_t>(r->selected)].handEye,
                                 s.gripperFromCamera),
                1.0);
      continue;
    }
    EXPECT_EQ(r.status().code(), StatusCode::Degenerate);
    EXPECT_NE(r.status().message().find("° (1σ)"), std::string::npos) << r.status().message();
  }
}

TEST(Degeneracy, GoodNoisyTwoAxisSetsStillSolve) {
  std::mt19937 rng(13);
  for (int t = 0; t < 10; ++t) {
    const Scene s = makeScene(rng, SceneClass::GoodTwoAxes, 8, 0.05, 0.0005);
    const auto r = handeye::solveHandEye(s.samples, HandEyeOptions{});
    ASSERT_TRUE(r) << r.status().message();
    ASSERT_GE(r->selected, 0);
    EXPECT_LT(
        rotationErrorDeg(r->results[static_cast<size_t>(r->selected)].handEye, s.gripperFromCamera),
        0.5);
    const auto& d = r->diagnostics;
    EXPECT_GT(d.rotationNoiseDeg, 0.03);  // the 0.1° of a motion, camera against robot
    EXPECT_LT(d.rotationNoiseDeg, 0.3);
    EXPECT_LT(d.leastDeterminedRotationDeg, 0.2);
    EXPECT_FALSE(d.singleAxis);
  }
}

}  // namespace
}  // namespace hew::degeneracy
