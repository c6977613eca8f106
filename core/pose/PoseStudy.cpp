#include "pose/PoseStudy.h"

#include "geometry/Rotation.h"
#include "geometry/Units.h"
#include "pose/PoseSolver.h"

#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <sstream>

namespace hew::pose {
namespace {

using geometry::kRadPerDeg;
constexpr double kSize = 0.1;  // 10 cm, the characteristic size of every object

struct Stat {
  int trials = 0, failures = 0;
  double orientation = 0, position = 0, iterations = 0;
  void add(const Expected<PoseResult>& r, const geometry::Rigid3& truth) {
    ++trials;
    if (!r) {
      ++failures;
      return;
    }
    orientation +=
        geometry::angleBetween(r->cameraFromObject.rotation(), truth.rotation()) / kRadPerDeg;
    position += (r->cameraFromObject.translation() - truth.translation()).norm() /
                truth.translation().norm();
    iterations += r->iterations;
  }
  int ok() const { return trials - failures; }
  double meanOrientation() const { return ok() ? orientation / ok() : NAN; }
  double meanPosition() const { return ok() ? position / ok() : NAN; }
  double meanIterations() const { return ok() ? iterations / ok() : NAN; }
  double convergedPct() const { return trials ? 100.0 * ok() / trials : NAN; }
};

Eigen::Matrix3d eulerRotation(std::mt19937& rng) {
  std::uniform_real_distribution<double> angle(0.0, 2.0 * M_PI);
  const double a = angle(rng), b = angle(rng), c = angle(rng);
  return (Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(b, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(c, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

PinholeIntrinsics nominal() {
  PinholeIntrinsics k;
  k.fx = k.fy = 800.0;
  k.cx = k.cy = 256.0;
  return k;
}

struct NoiseModel {
  const char* name;
  double gaussianPx, uniformPx, centreFraction, focalFraction;
};
const NoiseModel kNoise[] = {
    {"gauss-1px", 1.0, 0.0, 0.0, 0.0},                     // fig. 4.12, 4.13
    {"uniform-0.5px", 0.0, 0.5, 0.0, 0.0},                 // baseline of fig. 4.14c
    {"centre-15pct", 0.0, 0.0, 0.15, 0.0},                 // fig. 4.14a
    {"focal-10pct", 0.0, 0.0, 0.0, 0.10},                  // fig. 4.14b
    {"uniform-0.5px+centre-15pct", 0.0, 0.5, 0.15, 0.0},   // fig. 4.14c
    {"uniform-1px+all-intrinsics", 0.0, 1.0, 0.15, 0.10},  // fig. 4.14d
};

std::vector<Eigen::Vector2d> project(const std::vector<Eigen::Vector3d>& model,
                                     const geometry::Rigid3& pose, const PinholeIntrinsics& k,
                                     double gauss, double uniform, std::mt19937& rng) {
  std::normal_distribution<double> g(0.0, gauss > 0 ? gauss : 1.0);
  std::uniform_real_distribution<double> u(-uniform, uniform);
  std::vector<Eigen::Vector2d> px;
  px.reserve(model.size());
  for (const Eigen::Vector3d& p : model) {
    Eigen::Vector2d q = projectToPixel(k, pose * p);
    if (gauss > 0) q += Eigen::Vector2d(g(rng), g(rng));
    if (uniform > 0) q += Eigen::Vector2d(u(rng), u(rng));
    px.push_back(q);
  }
  return px;
}

PinholeIntrinsics perturbed(const NoiseModel& n, std::mt19937& rng) {
  PinholeIntrinsics k = nominal();
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  if (n.centreFraction > 0) {
    k.cx *= 1.0 + n.centreFraction * u(rng);
    k.cy *= 1.0 + n.centreFraction * u(rng);
  }
  if (n.focalFraction > 0) {
    k.fx *= 1.0 + n.focalFraction * u(rng);
    k.fy *= 1.0 + n.focalFraction * u(rng);
  }
  return k;
}

// Camera at `distance` from the object origin, elevation/azimuth as in fig. 4.17, looking at it.
geometry::Rigid3 viewOfPlane(double distance, double elevation, double azimuth) {
  const Eigen::Vector3d centre(distance * std::cos(elevation) * std::cos(azimuth),
                               distance * std::cos(elevation) * std::sin(azimuth),
                               distance * std::sin(elevation));
  const Eigen::Vector3d zc = -centre.normalized();
  Eigen::Vector3d xc = Eigen::Vector3d(-std::sin(azimuth), std::cos(azimuth), 0.0);  // horizontal
  const Eigen::Vector3d yc = zc.cross(xc);
  Eigen::Matrix3d r;
  r << xc, yc, zc;
  return geometry::Rigid3(r, centre).inverse();
}

const PoseMethod kAccuracyMethods[] = {PoseMethod::WeakPerspective,
                                       PoseMethod::Paraperspective,
                                       PoseMethod::ParaperspectiveOrthogonal,
                                       PoseMethod::ParaperspectiveRefined,
                                       PoseMethod::Nonlinear,
                                       PoseMethod::OpenCvIterative,
                                       PoseMethod::OpenCvEpnp,
                                       PoseMethod::OpenCvSqpnp};
const PoseMethod kPlanarMethods[] = {
    PoseMethod::WeakPerspective, PoseMethod::Paraperspective, PoseMethod::ParaperspectiveRefined,
    PoseMethod::Nonlinear,       PoseMethod::OpenCvIterative, PoseMethod::OpenCvEpnp,
    PoseMethod::OpenCvSqpnp,     PoseMethod::OpenCvIppe};

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

}  // namespace

bool PoseStudyOptions::check(std::string* why) const {
  if (rotations < 1 || azimuths < 1) {
    if (why) *why = "rotations and azimuths must be at least 1";
    return false;
  }
  if (!(convergenceTolerance > 0)) {
    if (why) *why = "convergenceTolerance must be positive";
    return false;
  }
  return true;
}

PoseStudyOptions PoseStudyOptions::quick() {
  PoseStudyOptions o;
  o.rotations = 20;
  o.azimuths = 12;
  return o;
}

Expected<PoseStudyTables> runPoseStudy(const PoseStudyOptions& o, ProgressSink& progress,
                                       const StopToken& stop) {
  std::string why;
  if (!o.check(&why)) return Status::invalidInput(why);
  std::mt19937 rng(o.seed);
  PoseStudyTables out;
  const std::vector<Eigen::Vector3d> tetra = {
      Eigen::Vector3d::Zero(), {kSize, 0, 0}, {0, kSize, 0}, {0, 0, kSize}};
  std::vector<Eigen::Vector3d> cube;
  for (int i = 0; i < 8; ++i)
    cube.emplace_back(kSize * (i & 1), kSize * ((i >> 1) & 1), kSize * ((i >> 2) & 1));
  PoseOptions poseOptions;
  poseOptions.maxReprojectionRmsPx = 0.0;  // the study measures every pose, however poor

  // ---- A: accuracy ------------------------------------------------------------------------
  struct AKey {
    std::string object, noise;
    int distance;
    PoseMethod method;
    bool operator<(const AKey& b) const {
      return std::tie(object, noise, distance, method) <
             std::tie(b.object, b.noise, b.distance, b.method);
    }
  };
  std::map<AKey, Stat> a;
  const int configs = 7;
  int done = 0;
  for (int obj = 0; obj < 2; ++obj) {
    const std::vector<Eigen::Vector3d>& model = obj == 0 ? tetra : cube;
    const char* objectName = obj == 0 ? "tetrahedron" : "cube";
    for (const NoiseModel& noise : kNoise) {
      if (obj == 1 && std::string(noise.name) != "gauss-1px")
        continue;  // fig. 4.13: cube with σ = 1 px
      for (int d = 2; d <= 26; d += 2) {
        if (stop.stopRequested()) return Status::cancelled("pose study cancelled");
        for (int r = 0; r < o.rotations; ++r) {
          const geometry::Rigid3 truth(eulerRotation(rng), Eigen::Vector3d(0, 0, d * kSize));
          const auto px = project(model, truth, nominal(), noise.gaussianPx, noise.uniformPx, rng);
          const PinholeIntrinsics k = perturbed(noise, rng);
          for (PoseMethod m : kAccuracyMethods)
            a[{objectName, noise.name, d, m}].add(estimatePose(m, model, px, k, poseOptions),
                                                  truth);
        }
      }
      progress.report(0.7 * ++done / configs,
                      std::string("accuracy ") + objectName + " " + noise.name);
    }
  }
  std::ostringstream csv;
  csv << "object,noise,distance_ratio,method,trials,failures,orientation_err_deg_mean,position_err_"
         "rel_mean,"
         "iterations_mean\n";
  for (const auto& [key, s] : a)
    csv << key.object << ',' << key.noise << ',' << key.distance << ','
        << poseMethodName(key.method) << ',' << s.trials << ',' << s.failures << ','
        << s.meanOrientation() << ',' << s.meanPosition() << ',' << s.meanIterations() << '\n';
  out.accuracyCsv = csv.str();

  // ---- B: convergence off axis ------------------------------------------------------------
  struct BKey {
    int angle;
    std::string reference;
    int distance;
    PoseMethod method;
    bool operator<(const BKey& b) const {
      return std::tie(angle, reference, distance, method) <
             std::tie(b.angle, b.reference, b.distance, b.method);
    }
  };
  std::map<BKey, Stat> b;
  for (int angle : {23, 30, 35}) {
    for (int d = 2; d <= 26; d += 2) {
      if (stop.stopRequested()) return Status::cancelled("pose study cancelled");
      for (int r = 0; r < o.rotations; ++r) {
        const double z = d * kSize;
        const geometry::Rigid3 truth(eulerRotation(rng),
                                     Eigen::Vector3d(z * std::tan(angle * kRadPerDeg), 0, z));
        const auto px = project(tetra, truth, nominal(), 1.0, 0.0, rng);
        for (int rule = 0; rule < 2; ++rule) {
          PoseOptions po = poseOptions;
          po.epsilonTolerance = o.convergenceTolerance;
          po.reference =
              rule == 0 ? ReferencePointRule::First : ReferencePointRule::ClosestToImageCentroid;
          for (PoseMethod m : {PoseMethod::WeakPerspective, PoseMethod::Paraperspective})
            b[{angle, rule == 0 ? "corner" : "nearest-centroid", d, m}].add(
                estimatePose(m, tetra, px, nominal(), po), truth);
        }
      }
    }
  }
  progress.report(0.8, "convergence");
  csv.str("");
  csv << "object,off_axis_deg,reference,distance_ratio,method,trials,converged_pct,iterations_mean,"
         "orientation_err_deg_mean\n";
  for (const auto& [key, s] : b)
    csv << "tetrahedron," << key.angle << ',' << key.reference << ',' << key.distance << ','
        << poseMethodName(key.method) << ',' << s.trials << ',' << s.convergedPct() << ','
        << s.meanIterations() << ',' << s.meanOrientation() << '\n';
  out.convergenceCsv = csv.str();

  // ---- C: coplanar accuracy (8 points) ----------------------------------------------------
  const std::vector<Eigen::Vector3d> plane8 = {{0, 0, 0},       {-0.05, -0.05, 0}, {0.05, -0.05, 0},
                                               {0.05, 0.05, 0}, {-0.05, 0.05, 0},  {0.05, 0.0, 0},
                                               {0.0, 0.05, 0},  {-0.05, 0.0, 0}};
  struct CKey {
    int distance, elevation;
    PoseMethod method;
    bool operator<(const CKey& b) const {
      return std::tie(distance, elevation, method) < std::tie(b.distance, b.elevation, b.method);
    }
  };
  std::map<CKey, Stat> c;
  for (int d : {4, 8, 16}) {
    for (int el = 10; el <= 90; el += 5) {
      if (stop.stopRequested()) return Status::cancelled("pose study cancelled");
      for (int az = 0; az < o.azimuths; ++az) {
        const geometry::Rigid3 truth =
            viewOfPlane(d * kSize, el * kRadPerDeg, 2.0 * M_PI * az / o.azimuths);
        const auto px = project(plane8, truth, nominal(), 0.0, 0.5, rng);
        for (PoseMethod m : kPlanarMethods)
          c[{d, el, m}].add(estimatePose(m, plane8, px, nominal(), poseOptions), truth);
      }
    }
  }
  progress.report(0.9, "coplanar accuracy");
  csv.str("");
  csv << "points,distance_ratio,elevation_deg,method,trials,failures,orientation_err_deg_mean,"
         "position_err_rel_mean\n";
  for (const auto& [key, s] : c)
    csv << "8," << key.distance << ',' << key.elevation << ',' << poseMethodName(key.method) << ','
        << s.trials << ',' << s.failures << ',' << s.meanOrientation() << ',' << s.meanPosition()
        << '\n';
  out.coplanarCsv = csv.str();

  // ---- D: coplanar ambiguity (4 points) ---------------------------------------------------
  const std::vector<Eigen::Vector3d> plane4 = {
      {0, 0, 0}, {kSize, 0, 0}, {kSize, kSize, 0}, {0, kSize, 0}};
  struct DKey {
    double noise;
    int distance, elevation;
    PoseMethod method;
    bool operator<(const DKey& b) const {
      return std::tie(noise, distance, elevation, method) <
             std::tie(b.noise, b.distance, b.elevation, b.method);
    }
  };
  std::map<DKey, std::pair<int, int>> dcount;  // (two acceptable, trials)
  for (double noise : {0.5, 1.0}) {
    for (int d : {4, 8, 16}) {
      for (int el = 10; el <= 90; el += 5) {
        if (stop.stopRequested()) return Status::cancelled("pose study cancelled");
        for (int az = 0; az < o.azimuths; ++az) {
          const geometry::Rigid3 truth =
              viewOfPlane(d * kSize, el * kRadPerDeg, 2.0 * M_PI * az / o.azimuths);
          const auto px = project(plane4, truth, nominal(), 0.0, noise, rng);
          PoseOptions po = poseOptions;
          po.ambiguityThresholdPx = noise;
          for (PoseMethod m :
               {PoseMethod::WeakPerspective, PoseMethod::Paraperspective, PoseMethod::OpenCvIppe}) {
            const auto r = estimatePose(m, plane4, px, nominal(), po);
            auto& cnt = dcount[{noise, d, el, m}];
            cnt.second++;
            if (r && r->ambiguous) cnt.first++;
          }
        }
      }
    }
  }
  progress.report(1.0, "coplanar ambiguity");
  csv.str("");
  csv << "points,noise_px,distance_ratio,elevation_deg,method,trials,two_acceptable_pct\n";
  for (const auto& [key, cnt] : dcount)
    csv << "4," << key.noise << ',' << key.distance << ',' << key.elevation << ','
        << poseMethodName(key.method) << ',' << cnt.second << ',' << 100.0 * cnt.first / cnt.second
        << '\n';
  out.ambiguityCsv = csv.str();

  // ---- Summary: the thesis' claims against the numbers ------------------------------------
  auto meanOver = [&](auto&& pick) {
    double s = 0;
    int n = 0;
    for (int d = 2; d <= 26; d += 2) {
      const double v = pick(d);
      if (std::isfinite(v)) {
        s += v;
        ++n;
      }
    }
    return n ? s / n : NAN;
  };
  std::ostringstream md;
  md << "| claim (thesis section 4.10) | measured here | holds? |\n|---|---|---|\n";
  {
    const Stat& p = a[{"tetrahedron", "gauss-1px", 6, PoseMethod::Paraperspective}];
    const Stat& w = a[{"tetrahedron", "gauss-1px", 6, PoseMethod::WeakPerspective}];
    const Stat& n = a[{"tetrahedron", "gauss-1px", 6, PoseMethod::Nonlinear}];
    md << "| tetrahedron, σ = 1 px, distance 6×: position error 0.6 % (linear) vs 0.53 % "
          "(nonlinear) | "
       << fmt("%.2f", 100 * w.meanPosition()) << " % weak, " << fmt("%.2f", 100 * p.meanPosition())
       << " % para, " << fmt("%.2f", 100 * n.meanPosition()) << " % nonlinear | "
       << (p.meanPosition() >= n.meanPosition() && p.meanPosition() < 2.5 * n.meanPosition() ? "yes"
                                                                                             : "no")
       << " |\n";
  }
  {
    const double w = meanOver([&](int d) {
      return a[{"tetrahedron", "gauss-1px", d, PoseMethod::WeakPerspective}].meanOrientation();
    });
    const double p = meanOver([&](int d) {
      return a[{"tetrahedron", "gauss-1px", d, PoseMethod::Paraperspective}].meanOrientation();
    });
    md << "| both linear iterations give the same accuracy (fig. 4.12) | mean orientation error "
          "over the 13 distances: "
       << fmt("%.3f", w) << "° weak, " << fmt("%.3f", p) << "° para | "
       << (std::abs(w - p) < 0.1 * p ? "yes" : "no") << " |\n";
    const double orth = meanOver([&](int d) {
      return a[{"tetrahedron", "gauss-1px", d, PoseMethod::ParaperspectiveOrthogonal}]
          .meanOrientation();
    });
    const double nl = meanOver([&](int d) {
      return a[{"tetrahedron", "gauss-1px", d, PoseMethod::Nonlinear}].meanOrientation();
    });
    const double sq = meanOver([&](int d) {
      return a[{"tetrahedron", "gauss-1px", d, PoseMethod::OpenCvSqpnp}].meanOrientation();
    });
    md << "| orthogonalisation (4.7) improves the orientation, nonlinear best (fig. 4.12a) | "
       << fmt("%.3f", p) << "° para, " << fmt("%.3f", orth) << "° para+orth, " << fmt("%.3f", nl)
       << "° nonlinear, " << fmt("%.3f", sq) << "° OpenCV SQPNP | "
       << (orth < p && nl <= orth * 1.05 ? "yes" : "partly") << " |\n";
    const double cp = meanOver([&](int d) {
      return a[{"cube", "gauss-1px", d, PoseMethod::Paraperspective}].meanOrientation();
    });
    const double cn = meanOver([&](int d) {
      return a[{"cube", "gauss-1px", d, PoseMethod::Nonlinear}].meanOrientation();
    });
    md << "| with 8 points (cube, fig. 4.13) the linear/nonlinear gap shrinks | cube: "
       << fmt("%.3f", cp) << "° para vs " << fmt("%.3f", cn) << "° nonlinear (ratio "
       << fmt("%.2f", cp / cn) << "; tetrahedron " << fmt("%.2f", p / nl) << ") | "
       << (cp / cn < p / nl ? "yes" : "no") << " |\n";
  }
  {
    const Stat& c0 = a[{"tetrahedron", "centre-15pct", 4, PoseMethod::Paraperspective}];
    const Stat& c1 = a[{"tetrahedron", "centre-15pct", 20, PoseMethod::Paraperspective}];
    md << "| (u_c, v_c) errors matter less far away (section 4.8, fig. 4.14a) | ±15 % centre: "
       << fmt("%.2f", c0.meanOrientation()) << "° at 4×, " << fmt("%.2f", c1.meanOrientation())
       << "° at 20× | " << (c1.meanOrientation() < c0.meanOrientation() ? "yes" : "no") << " |\n";
  }
  for (int angle : {23, 30}) {
    const double w = meanOver([&](int d) {
      return b[{angle, "corner", d, PoseMethod::WeakPerspective}].meanIterations();
    });
    const double p = meanOver([&](int d) {
      return b[{angle, "corner", d, PoseMethod::Paraperspective}].meanIterations();
    });
    md << "| fewer iterations for paraperspective at " << angle
       << "° off axis (fig. 4.15) | mean over distances: " << fmt("%.1f", w) << " weak vs "
       << fmt("%.1f", p) << " para (ε tol " << fmt("%g", o.convergenceTolerance) << ") | "
       << (p < w ? "yes" : "no") << " |\n";
  }
  {
    const double p0 = meanOver([&](int d) {
      return b[{23, "corner", d, PoseMethod::Paraperspective}].meanIterations();
    });
    const double p1 = meanOver([&](int d) {
      return b[{35, "corner", d, PoseMethod::Paraperspective}].meanIterations();
    });
    const double w0 = meanOver([&](int d) {
      return b[{23, "corner", d, PoseMethod::WeakPerspective}].meanIterations();
    });
    const double w1 = meanOver([&](int d) {
      return b[{35, "corner", d, PoseMethod::WeakPerspective}].meanIterations();
    });
    md << "| paraperspective convergence independent of the off-axis angle, weak perspective "
          "degrades | 23°→35°: para "
       << fmt("%.1f", p0) << "→" << fmt("%.1f", p1) << ", weak " << fmt("%.1f", w0) << "→"
       << fmt("%.1f", w1) << " iterations | "
       << (std::abs(p1 - p0) < 0.25 * p0 && w1 - w0 > p1 - p0 ? "yes" : "no") << " |\n";
  }
  for (int angle : {30, 35}) {
    const Stat& w = b[{angle, "corner", 2, PoseMethod::WeakPerspective}];
    const Stat& p = b[{angle, "corner", 2, PoseMethod::Paraperspective}];
    const Stat& w4 = b[{angle, "corner", 4, PoseMethod::WeakPerspective}];
    const Stat& p4 = b[{angle, "corner", 4, PoseMethod::Paraperspective}];
    md << "| convergence close to the camera at " << angle
       << "° (fig. 4.16): para better | converged at 2×: " << fmt("%.1f", w.convergedPct())
       << " % weak, " << fmt("%.1f", p.convergedPct())
       << " % para; at 4×: " << fmt("%.1f", w4.convergedPct()) << " % / "
       << fmt("%.1f", p4.convergedPct()) << " % | "
       << (p.convergedPct() >= w.convergedPct() && p4.convergedPct() >= w4.convergedPct() ? "yes"
                                                                                          : "no")
       << " |\n";
  }
  {
    const Stat& face = c[{4, 90, PoseMethod::Paraperspective}];
    const Stat& graze = c[{4, 20, PoseMethod::Paraperspective}];
    const Stat& faceN = c[{4, 90, PoseMethod::Nonlinear}];
    const Stat& faceI = c[{4, 90, PoseMethod::OpenCvIppe}];
    md << "| coplanar: orientation errors largest facing the plane (≈10°), small at grazing views "
          "(fig. 4.18) | 8 points, 4×: "
       << fmt("%.2f", face.meanOrientation()) << "° at 90°, "
       << fmt("%.2f", graze.meanOrientation()) << "° at 20° elevation (nonlinear "
       << fmt("%.2f", faceN.meanOrientation()) << "°, IPPE " << fmt("%.2f", faceI.meanOrientation())
       << "° at 90°) | " << (face.meanOrientation() > 2 * graze.meanOrientation() ? "yes" : "no")
       << " |\n";
    double lin = 0, nl = 0;
    int n = 0;
    for (int d : {4, 8, 16})
      for (int el = 10; el <= 90; el += 5) {
        lin += c[{d, el, PoseMethod::Paraperspective}].meanOrientation();
        nl += c[{d, el, PoseMethod::Nonlinear}].meanOrientation();
        ++n;
      }
    md << "| coplanar: linear iteration as accurate as nonlinear (fig. 4.18) | mean orientation "
          "error "
       << fmt("%.2f", lin / n) << "° para vs " << fmt("%.2f", nl / n) << "° nonlinear | "
       << (lin / n < 1.3 * nl / n ? "yes" : "no") << " |\n";
  }
  {
    auto pct = [&](double noise, int d, PoseMethod m) {
      double s = 0;
      int n = 0;
      for (int el = 10; el <= 90; el += 5) {
        const auto& cnt = dcount[{noise, d, el, m}];
        s += 100.0 * cnt.first / std::max(1, cnt.second);
        ++n;
      }
      return s / n;
    };
    md << "| two acceptable poses more likely far away and with more noise (fig. 4.19) | para, "
          "mean over elevations: ±0.5 px "
       << fmt("%.0f", pct(0.5, 4, PoseMethod::Paraperspective)) << "/"
       << fmt("%.0f", pct(0.5, 8, PoseMethod::Paraperspective)) << "/"
       << fmt("%.0f", pct(0.5, 16, PoseMethod::Paraperspective)) << " % at 4/8/16×; ±1 px "
       << fmt("%.0f", pct(1.0, 4, PoseMethod::Paraperspective)) << "/"
       << fmt("%.0f", pct(1.0, 8, PoseMethod::Paraperspective)) << "/"
       << fmt("%.0f", pct(1.0, 16, PoseMethod::Paraperspective))
       << " % (IPPE ±1 px: " << fmt("%.0f", pct(1.0, 4, PoseMethod::OpenCvIppe)) << "/"
       << fmt("%.0f", pct(1.0, 8, PoseMethod::OpenCvIppe)) << "/"
       << fmt("%.0f", pct(1.0, 16, PoseMethod::OpenCvIppe)) << " %) | "
       << (pct(0.5, 16, PoseMethod::Paraperspective) > pct(0.5, 4, PoseMethod::Paraperspective) &&
                   pct(1.0, 8, PoseMethod::Paraperspective) >=
                       pct(0.5, 8, PoseMethod::Paraperspective)
               ? "yes"
               : "no")
       << " |\n";
  }
  out.summaryMarkdown = md.str();
  return out;
}

}  // namespace hew::pose
