// `handeye-workbench study handeye`: the stability study of thesis section 2.8, and a
// variant on absolute poses that OpenCV's calibrateHandEye takes too (identical data).
#include "cli/Command.h"
#include "cli/StudyNoise.h"
#include "geometry/Rotation.h"
#include "handeye/HandEye.h"
#include "handeye/NonlinearSolver.h"
#include "handeye/RotationSolvers.h"
#include "session/PoseCsv.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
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

struct StudyArgs {
  std::string out = "study-handeye";
  int trials = 1000;
  unsigned seed = 1995;
  int poses = 10;
};

// X = cameraFromGripper with ‖t‖ = 157 mm (section 2.8).
Rigid3 randomX(std::mt19937& rng, bool halfTurn) {
  std::normal_distribution<double> g;
  Eigen::Vector3d t(g(rng), g(rng), g(rng));
  t *= 0.157 / t.norm();
  if (halfTurn) {
    const Eigen::Vector3d axis = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    return {geometry::rotationFromAxisAngle(axis, kPi), t};
  }
  return {haarRotation(rng), t};
}

// Camera positions A_i = cameraFromTarget: Haar-random orientations (relative motion
// angles then follow the density (1 − cos θ)/π on [0, π]: median ≈ 126°, up to 180°),
// target 0.4–0.8 m in front.
std::vector<Rigid3> cameraPositions(std::mt19937& rng, int count) {
  std::uniform_real_distribution<double> u(-0.15, 0.15), depth(0.4, 0.8);
  std::vector<Rigid3> a;
  for (int i = 0; i < count; ++i)
    a.emplace_back(haarRotation(rng), Eigen::Vector3d(u(rng), u(rng), depth(rng)));
  return a;
}

// Camera motions for the thesis protocol: axes uniform on the sphere with every pair at
// least 30° apart, angles uniform in [30°, 180°], translations 0.1–0.3 m in a uniform
// direction. (Two motions with nearly parallel axes or small angles leave the translation
// undetermined; the thesis' figures assume well-posed motions.)
std::vector<Rigid3> cameraMotions(std::mt19937& rng, int count) {
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> angle(kPi / 6.0, kPi), length(0.1, 0.3);
  std::vector<Eigen::Vector3d> axes;
  std::vector<Rigid3> out;
  while (static_cast<int>(out.size()) < count) {
    const Eigen::Vector3d axis = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    bool separated = true;
    for (const auto& other : axes)
      separated = separated && std::abs(axis.dot(other)) < std::cos(kPi / 6.0);
    if (!separated && axes.size() < 6) continue;  // beyond 6 axes the sphere is crowded: accept
    axes.push_back(axis);
    const Eigen::Vector3d dir = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    out.emplace_back(geometry::rotationFromAxisAngle(axis, angle(rng)), length(rng) * dir);
  }
  return out;
}

struct Accumulator {
  double sumRot2 = 0.0, sumTr2 = 0.0;
  int count = 0, failures = 0;
  int coverageHits = 0, coverageTotal = 0;
  void add(const Rigid3& estimate, const Rigid3& truth) {
    sumRot2 += (estimate.rotation() - truth.rotation()).squaredNorm();
    sumTr2 += (estimate.translation() - truth.translation()).squaredNorm();
    ++count;
  }
};

struct Row {
  std::string protocol, noise, parts, xRotation;
  double levelPct;
  int n;
};

void writeRow(std::ostream& out, const Row& r, const std::string& method, const Accumulator& a,
              double tNorm) {
  out << r.protocol << ',' << r.noise << ',' << r.parts << ',' << r.xRotation << ',' << r.levelPct
      << ',' << r.n << ',' << method << ',';
  if (a.count > 0)
    out << std::sqrt(a.sumRot2 / a.count) << ',' << std::sqrt(a.sumTr2 / a.count) / tNorm << ',';
  else
    out << ",,";
  out << a.failures << ',';
  if (a.coverageTotal > 0) out << static_cast<double>(a.coverageHits) / a.coverageTotal;
  out << '\n';
}

// Thesis protocol: n camera motions (cameraMotions), B = X⁻¹ A X, noise on the
// motions' rotation axes (angle kept) and translations; our three solvers.
void motionProtocol(std::mt19937& rng, const Row& row, const Noise& rotNoise, const Noise& trNoise,
                    int trials, std::ostream& out) {
  Accumulator acc[3];
  for (int trial = 0; trial < trials; ++trial) {
    const Rigid3 x = randomX(rng, false);
    const auto motions = cameraMotions(rng, row.n);
    std::vector<Rigid3> as, bs;
    double nominal = 0.0;
    for (int i = 0; i < row.n; ++i) {
      const Rigid3& a = motions[static_cast<size_t>(i)];
      const Rigid3 b = x.inverse() * a * x;  // A X = X B
      as.push_back(a);
      bs.push_back(b);
      nominal += a.translation().norm() + b.translation().norm();
    }
    nominal /= 2.0 * row.n;
    handeye::RotationTranslationProblem pr;
    for (int i = 0; i < row.n; ++i) {
      auto aa = geometry::axisAngleFromRotation(as[static_cast<size_t>(i)].rotation());
      auto bb = geometry::axisAngleFromRotation(bs[static_cast<size_t>(i)].rotation());
      const Eigen::Vector3d nA = (aa.axis + rotNoise.vec(rng)).normalized();
      const Eigen::Vector3d nB = (bb.axis + rotNoise.vec(rng)).normalized();
      pr.v.push_back(nB);
      pr.vPrime.push_back(nA);
      pr.k.push_back(geometry::rotationFromAxisAngle(nA, aa.angle));
      pr.p.push_back(bs[static_cast<size_t>(i)].translation() + nominal * trNoise.vec(rng));
      pr.pPrime.push_back(as[static_cast<size_t>(i)].translation() + nominal * trNoise.vec(rng));
      pr.angle.push_back(aa.angle);
      pr.useAxis.push_back(true);
    }
    auto tsai = handeye::solveRotationTsaiLenz(pr);
    auto quat = handeye::solveRotationQuaternion(pr);
    Expected<Eigen::Vector3d> tTsai = tsai ? handeye::solveTranslationLinear(pr, *tsai)
                                           : Expected<Eigen::Vector3d>(tsai.status());
    Expected<Eigen::Vector3d> tQuat = quat ? handeye::solveTranslationLinear(pr, *quat)
                                           : Expected<Eigen::Vector3d>(quat.status());
    if (tsai && tTsai)
      acc[0].add(Rigid3(*tsai, *tTsai), x);
    else
      ++acc[0].failures;
    if (quat && tQuat) {
      acc[1].add(Rigid3(*quat, *tQuat), x);
      handeye::NonlinearOptions no;
      no.computeCovariance = false;
      auto nl = handeye::solveNonlinear(pr, *quat, *tQuat, no);
      if (nl)
        acc[2].add(Rigid3(nl->rotation, nl->translation), x);
      else
        ++acc[2].failures;
    } else {
      ++acc[1].failures;
      ++acc[2].failures;
    }
  }
  const char* names[] = {"tsai-lenz", "quaternion", "nonlinear"};
  for (int m = 0; m < 3; ++m) writeRow(out, row, names[m], acc[m], 0.157);
}

// Absolute poses perturbed, every method (ours with all pairs, as OpenCV builds) on the
// same samples; coverage of the nonlinear method's reported 1σ.
void absoluteProtocol(std::mt19937& rng, const Row& row, const Noise& rotNoise,
                      const Noise& trNoise, int trials, std::ostream& out) {
  const std::vector<std::pair<std::string, cv::HandEyeCalibrationMethod>> opencv = {
      {"opencv-tsai", cv::CALIB_HAND_EYE_TSAI},
      {"opencv-park", cv::CALIB_HAND_EYE_PARK},
      {"opencv-horaud", cv::CALIB_HAND_EYE_HORAUD},
      {"opencv-andreff", cv::CALIB_HAND_EYE_ANDREFF},
      {"opencv-daniilidis", cv::CALIB_HAND_EYE_DANIILIDIS}};
  std::map<std::string, Accumulator> acc;
  const std::vector<std::string> ours = {"tsai-lenz", "quaternion", "nonlinear"};
  handeye::HandEyeOptions options;
  options.motions = handeye::MotionSet::AllPairs;
  options.methods = {handeye::Method::TsaiLenz, handeye::Method::Quaternion,
                     handeye::Method::Nonlinear};
  for (int trial = 0; trial < trials; ++trial) {
    const Rigid3 x = randomX(rng, row.xRotation == "pi");  // cameraFromGripper
    const Rigid3 baseFromTarget(haarRotation(rng), Eigen::Vector3d(0.6, 0.1, 0.2));
    const auto positions = cameraPositions(rng, row.n);
    double nominal = 0.0;
    std::vector<handeye::PoseSample> samples;
    for (int i = 0; i < row.n; ++i) {
      const Rigid3& cameraFromTarget = positions[static_cast<size_t>(i)];
      const Rigid3 baseFromGripper = baseFromTarget * cameraFromTarget.inverse() * x;
      samples.push_back({std::to_string(i), baseFromGripper, cameraFromTarget});
    }
    for (int i = 0; i + 1 < row.n; ++i) {
      const Rigid3 a =
          positions[static_cast<size_t>(i + 1)] * positions[static_cast<size_t>(i)].inverse();
      nominal += 2.0 * a.translation().norm();  // |t_A| = |t_B| up to X's lever arm; average both
    }
    nominal /= 2.0 * (row.n - 1);
    for (auto& s : samples) {
      s.cameraFromTarget = Rigid3(
          geometry::rotationFromRotationVector(rotNoise.vec(rng)) * s.cameraFromTarget.rotation(),
          s.cameraFromTarget.translation() + nominal * trNoise.vec(rng));
      s.baseFromGripper = Rigid3(
          geometry::rotationFromRotationVector(rotNoise.vec(rng)) * s.baseFromGripper.rotation(),
          s.baseFromGripper.translation() + nominal * trNoise.vec(rng));
    }
    const Rigid3 gripperFromCamera = x.inverse();
    auto report = handeye::solveHandEye(samples, options);
    for (size_t m = 0; m < ours.size(); ++m) {
      Accumulator& a = acc[ours[m]];
      if (!report || !report->results[m].ok) {
        ++a.failures;
        continue;
      }
      const auto& r = report->results[m];
      a.add(r.handEye.inverse(), x);
      if (r.uncertainty.available) {
        // Error of gripperFromCamera in the reported tangent space: R = Exp(ω) R̂.
        const Eigen::Vector3d w = geometry::rotationVectorFromRotation(
            gripperFromCamera.rotation() * r.handEye.rotation().transpose());
        const Eigen::Vector3d dt = gripperFromCamera.translation() - r.handEye.translation();
        for (int k = 0; k < 6; ++k) {
          const double e = k < 3 ? w(k) : dt(k - 3);
          a.coverageHits += std::abs(e) <= std::sqrt(r.uncertainty.covariance(k, k)) ? 1 : 0;
          ++a.coverageTotal;
        }
      }
    }
    std::vector<cv::Mat> rG, tG, rC, tC;
    for (const auto& s : samples) {
      cv::Mat r1(3, 3, CV_64F), t1(3, 1, CV_64F), r2(3, 3, CV_64F), t2(3, 1, CV_64F);
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) {
          r1.at<double>(i, j) = s.baseFromGripper.rotation()(i, j);
          r2.at<double>(i, j) = s.cameraFromTarget.rotation()(i, j);
        }
        t1.at<double>(i) = s.baseFromGripper.translation()(i);
        t2.at<double>(i) = s.cameraFromTarget.translation()(i);
      }
      rG.push_back(r1);
      tG.push_back(t1);
      rC.push_back(r2);
      tC.push_back(t2);
    }
    for (const auto& [name, method] : opencv) {
      Accumulator& a = acc[name];
      cv::Mat r, t;
      try {
        cv::calibrateHandEye(rG, tG, rC, tC, r, t, method);
      } catch (const cv::Exception&) {
        ++a.failures;
        continue;
      }
      Eigen::Matrix3d re;
      Eigen::Vector3d te;
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) re(i, j) = r.at<double>(i, j);
        te(i) = t.at<double>(i);
      }
      if (!re.allFinite() || !te.allFinite()) {
        ++a.failures;
        continue;
      }
      a.add(Rigid3(re, te).inverse(), x);  // R_cam2gripper is gripperFromCamera
    }
  }
  for (const auto& name : ours) writeRow(out, row, name, acc[name], 0.157);
  for (const auto& [name, method] : opencv) writeRow(out, row, name, acc[name], 0.157);
}

int runStudy(const StudyArgs& a) {
  if (a.trials < 1 || a.poses < 3) {
    std::cerr << "error: --trials must be ≥ 1 and --poses ≥ 3\n";
    return 2;
  }
  std::error_code ec;
  std::filesystem::create_directories(a.out, ec);
  if (ec) {
    std::cerr << "error: cannot create '" << a.out << "': " << ec.message() << "\n";
    return 2;
  }
  std::ostringstream csv;
  csv << std::setprecision(6);
  csv << "protocol,noise,parts,x_rotation,level_pct,n,method,e_rot,e_tr_rel,failures,coverage_"
         "1sigma\n";
  std::mt19937 rng(a.seed);
  std::vector<double> levels;
  for (int k = 1; k <= 12; ++k) levels.push_back(0.5 * k);
  int done = 0;
  const int total = 4 * 12 + 8 + 12 + 3;
  auto progress = [&] { std::cerr << "\rstudy handeye: " << ++done << "/" << total << std::flush; };
  // Figures 2.8–2.11: n = 2 motions, noise on rotation axes only or on both parts.
  for (bool gaussian : {false, true})
    for (bool both : {false, true})
      for (double level : levels) {
        const Noise rot{gaussian, level / 100.0};
        const Noise tr{gaussian, both ? level / 100.0 : 0.0};
        motionProtocol(rng,
                       {"motion", gaussian ? "gaussian" : "uniform",
                        both ? "rotation+translation" : "rotation", "random", level, 2},
                       rot, tr, a.trials, csv);
        progress();
      }
  // Figure 2.12: n = 2..9, Gaussian 6 % on the axes, 2 % on the translations.
  for (int n = 2; n <= 9; ++n) {
    motionProtocol(rng, {"motion", "gaussian", "rotation+translation", "random", 6.0, n},
                   Noise{true, 0.06}, Noise{true, 0.02}, a.trials, csv);
    progress();
  }
  // Absolute poses, every method on identical data (Gaussian, both parts).
  for (double level : levels) {
    absoluteProtocol(rng,
                     {"absolute", "gaussian", "rotation+translation", "random", level, a.poses},
                     Noise{true, level / 100.0}, Noise{true, level / 100.0}, a.trials, csv);
    progress();
  }
  // X rotating by exactly π (a camera mounted half a turn about the flange axis).
  for (double level : {0.5, 2.0, 6.0}) {
    absoluteProtocol(rng, {"absolute", "gaussian", "rotation+translation", "pi", level, a.poses},
                     Noise{true, level / 100.0}, Noise{true, level / 100.0}, a.trials, csv);
    progress();
  }
  std::cerr << "\n";
  const std::string path = (std::filesystem::path(a.out) / "handeye-study.csv").string();
  const Status st = session::writeFileAtomically(path, csv.str());
  if (!st.isOk()) {
    std::cerr << "error: " << st.message() << "\n";
    return 2;
  }
  std::cout << "wrote " << path << " (" << a.trials << " configurations per level)\n";
  return 0;
}

}  // namespace

void registerStudyHandEyeCommand(CLI::App& app, CommandContext& context) {
  auto args = std::make_shared<StudyArgs>();
  CLI::App* cmd =
      studyCommand(app)->add_subcommand("handeye",
                                        "Thesis section 2.8 stability study (and the absolute-pose "
                                        "variant with OpenCV's five methods)");
  cmd->add_option("--out", args->out, "output folder (handeye-study.csv)")->capture_default_str();
  cmd->add_option("--trials", args->trials, "random configurations per noise level")
      ->capture_default_str();
  cmd->add_option("--poses", args->poses, "samples per configuration in the absolute-pose variant")
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "random seed")->capture_default_str();
  cmd->callback([args, &context] { context.exitCode = runStudy(*args); });
}

}  // namespace hew::cli
