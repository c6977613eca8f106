// `handeye-workbench study robot-world`: thesis section 2.10.3 (figures 2.16–2.19) for the
// linear (Zhuang) and nonlinear AX = ZB methods, with OpenCV's calibrateRobotWorldHandEye
// (Shah, Li) on identical data.
#include "cli/Command.h"
#include "cli/StudyNoise.h"
#include "geometry/Rotation.h"
#include "handeye/RobotWorld.h"
#include "session/PoseCsv.h"

#include <Eigen/Geometry>
#include <opencv2/calib3d.hpp>

#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <random>
#include <sstream>

namespace hew::cli {

namespace {

using geometry::Rigid3;
using study::haarRotation;
using study::kPi;
using study::Noise;
using study::randomDirection;

struct Args {
  std::string out = "study-robot-world";
  int trials = 500;
  unsigned seed = 2010;
};

// Section 2.8's perturbation applied to a pose: its rotation axis moved (angle kept) and its
// translation moved by `nominal` times the noise.
Rigid3 perturb(std::mt19937& rng, const Rigid3& t, const Noise& axis, const Noise& trans,
               double nominal) {
  const auto aa = geometry::axisAngleFromRotation(t.rotation());
  const Eigen::Vector3d n = (aa.axis + axis.vec(rng)).normalized();
  return {geometry::rotationFromAxisAngle(n, aa.angle), t.translation() + nominal * trans.vec(rng)};
}

struct Acc {
  double rotX = 0, trX = 0, rotZ = 0, trZ = 0;
  int n = 0, failures = 0, covHits = 0, covTotal = 0;
};

void run(std::mt19937& rng, const std::string& noiseName, const std::string& perturbed,
         double levelPct, int n, const Noise& axis, const Noise& trans, int trials,
         std::ostream& out) {
  std::map<std::string, Acc> acc;
  const std::vector<std::string> names = {"zhuang-linear", "nonlinear", "opencv-shah", "opencv-li"};
  for (int trial = 0; trial < trials; ++trial) {
    // ‖t_X‖ = 229 mm, ‖t_Z‖ = 768 mm as in the thesis.
    const Rigid3 x(haarRotation(rng), 0.229 * randomDirection(rng));  // cameraFromGripper
    const Rigid3 z(haarRotation(rng), 0.768 * randomDirection(rng));  // targetFromBase
    std::vector<Rigid3> b, a;
    for (int i = 0; i < n; ++i) {
      const Rigid3 bi(haarRotation(rng), Eigen::Vector3d(0.3, 0.0, 0.4) +
                                             0.2 * randomDirection(rng));  // baseFromGripper
      b.push_back(bi);
      a.push_back(z * bi * x.inverse());  // A X = Z B
    }
    double nominalA = 0, nominalB = 0;
    for (int i = 0; i < n; ++i) {
      nominalA += a[static_cast<size_t>(i)].translation().norm() / n;
      nominalB += b[static_cast<size_t>(i)].translation().norm() / n;
    }
    std::vector<handeye::PoseSample> samples;
    for (int i = 0; i < n; ++i) {
      Rigid3 bi = perturb(rng, b[static_cast<size_t>(i)], axis, trans, nominalB);
      Rigid3 ai = a[static_cast<size_t>(i)];
      if (perturbed == "robot+camera") ai = perturb(rng, ai, axis, trans, nominalA);
      samples.push_back({std::to_string(i), bi, ai.inverse()});
    }
    handeye::RobotWorldOptions o;
    // The study feeds n = 3 samples whose motions may be small: it measures accuracy, so the
    // refusal thresholds of the interactive tool are relaxed here.
    o.handEye.minMotionAngleDeg = 0.0;
    o.handEye.minAxisSpreadDeg = 0.0;
    auto report = handeye::solveRobotWorld(samples, o);
    for (size_t m = 0; m < 2; ++m) {
      Acc& r = acc[names[m]];
      if (!report || !report->results[m].ok) {
        ++r.failures;
        continue;
      }
      const auto& res = report->results[m];
      r.rotX +=
          geometry::angleBetween(res.handEye.inverse().rotation(), x.rotation()) * 180.0 / kPi;
      r.trX +=
          (res.handEye.inverse().translation() - x.translation()).norm() / x.translation().norm();
      r.rotZ += geometry::angleBetween(res.world.inverse().rotation(), z.rotation()) * 180.0 / kPi;
      r.trZ +=
          (res.world.inverse().translation() - z.translation()).norm() / z.translation().norm();
      ++r.n;
      if (res.uncertaintyHandEye.available) {
        const Rigid3 truth = x.inverse();  // gripperFromCamera, as reported
        const Eigen::Vector3d w = geometry::rotationVectorFromRotation(
            truth.rotation() * res.handEye.rotation().transpose());
        const Eigen::Vector3d dt = truth.translation() - res.handEye.translation();
        for (int k = 0; k < 6; ++k) {
          const double e = k < 3 ? w(k) : dt(k - 3);
          r.covHits += std::abs(e) <= std::sqrt(res.uncertaintyHandEye.covariance(k, k)) ? 1 : 0;
          ++r.covTotal;
        }
      }
    }
    std::vector<cv::Mat> rW2C, tW2C, rB2G, tB2G;
    for (const auto& s : samples) {
      const Rigid3 gripperFromBase = s.baseFromGripper.inverse();
      cv::Mat r1(3, 3, CV_64F), t1(3, 1, CV_64F), r2(3, 3, CV_64F), t2(3, 1, CV_64F);
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) {
          r1.at<double>(i, j) = s.cameraFromTarget.rotation()(i, j);
          r2.at<double>(i, j) = gripperFromBase.rotation()(i, j);
        }
        t1.at<double>(i) = s.cameraFromTarget.translation()(i);
        t2.at<double>(i) = gripperFromBase.translation()(i);
      }
      rW2C.push_back(r1);
      tW2C.push_back(t1);
      rB2G.push_back(r2);
      tB2G.push_back(t2);
    }
    for (const auto& [name, method] :
         {std::pair<std::string, cv::RobotWorldHandEyeCalibrationMethod>{
              "opencv-shah", cv::CALIB_ROBOT_WORLD_HAND_EYE_SHAH},
          {"opencv-li", cv::CALIB_ROBOT_WORLD_HAND_EYE_LI}}) {
      Acc& r = acc[name];
      cv::Mat rB2W, tB2W, rG2C, tG2C;
      try {
        cv::calibrateRobotWorldHandEye(rW2C, tW2C, rB2G, tB2G, rB2W, tB2W, rG2C, tG2C, method);
      } catch (const cv::Exception&) {
        ++r.failures;
        continue;
      }
      Eigen::Matrix3d rz, rx;
      Eigen::Vector3d tz, tx;
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) {
          rz(i, j) = rB2W.at<double>(i, j);
          rx(i, j) = rG2C.at<double>(i, j);
        }
        tz(i) = tB2W.at<double>(i);
        tx(i) = tG2C.at<double>(i);
      }
      if (!rz.allFinite() || !rx.allFinite() || !tz.allFinite() || !tx.allFinite()) {
        ++r.failures;
        continue;
      }
      // world_from_base = Z (targetFromBase), camera_from_gripper = X.
      r.rotX += geometry::angleBetween(rx, x.rotation()) * 180.0 / kPi;
      r.trX += (tx - x.translation()).norm() / x.translation().norm();
      r.rotZ += geometry::angleBetween(rz, z.rotation()) * 180.0 / kPi;
      r.trZ += (tz - z.translation()).norm() / z.translation().norm();
      ++r.n;
    }
  }
  for (const auto& name : names) {
    const Acc& r = acc[name];
    out << noiseName << ',' << perturbed << ',' << levelPct << ',' << n << ',' << name << ',';
    if (r.n > 0)
      out << r.rotX / r.n << ',' << r.trX / r.n << ',' << r.rotZ / r.n << ',' << r.trZ / r.n << ',';
    else
      out << ",,,,";
    out << r.failures << ',';
    if (r.covTotal > 0) out << static_cast<double>(r.covHits) / r.covTotal;
    out << '\n';
  }
}

int runStudy(const Args& a) {
  if (a.trials < 1) {
    std::cerr << "error: --trials must be at least 1\n";
    return 2;
  }
  std::error_code ec;
  std::filesystem::create_directories(a.out, ec);
  if (ec) {
    std::cerr << "error: cannot create '" << a.out << "': " << ec.message() << "\n";
    return 2;
  }
  std::ostringstream csv;
  csv << std::setprecision(6)
      << "noise,perturbed,level_pct,n,method,x_rot_err_deg,x_tr_err_rel,z_rot_err_deg,z_tr_err_rel,"
         "failures,coverage_1sigma_x\n";
  std::mt19937 rng(a.seed);
  // Figures 2.16 (uniform) and 2.17 (Gaussian): noise on the rotation axes, n = 3.
  for (bool gaussian : {false, true})
    for (int k = 1; k <= 12; ++k)
      run(rng, gaussian ? "gaussian" : "uniform", "robot+camera", 0.5 * k, 3,
          Noise{gaussian, 0.005 * k}, Noise{}, a.trials, csv);
  // Figures 2.18 (robot poses only) and 2.19 (robot and camera): Gaussian 6 % axes, 2 %
  // translations.
  for (const std::string perturbed : {"robot", "robot+camera"})
    for (int n = 3; n <= 8; ++n)
      run(rng, "gaussian", perturbed, 6.0, n, Noise{true, 0.06}, Noise{true, 0.02}, a.trials, csv);
  const std::string path = (std::filesystem::path(a.out) / "robot-world-study.csv").string();
  const Status st = session::writeFileAtomically(path, csv.str());
  if (!st.isOk()) {
    std::cerr << "error: " << st.message() << "\n";
    return 2;
  }
  std::cout << "wrote " << path << " (" << a.trials << " configurations per level)\n";
  return 0;
}

}  // namespace

void registerStudyRobotWorldCommand(CLI::App& app, CommandContext& context) {
  auto args = std::make_shared<Args>();
  CLI::App* cmd = studyCommand(app)->add_subcommand(
      "robot-world",
      "Thesis section 2.10.3: AX = ZB linear vs nonlinear, with OpenCV's Shah and Li");
  cmd->add_option("--out", args->out, "output folder (robot-world-study.csv)")
      ->capture_default_str();
  cmd->add_option("--trials", args->trials, "noise configurations per level")
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "random seed")->capture_default_str();
  cmd->callback([args, &context] { context.exitCode = runStudy(*args); });
}

}  // namespace hew::cli
