#include "study/RobotWorldStudy.h"

#include "geometry/Rotation.h"
#include "handeye/RobotWorld.h"
#include "study/OpenCvPeer.h"
#include "study/StudyMarkdown.h"
#include "study/StudyNoise.h"
#include "study/detail/CaseRunner.h"
#include "study/detail/Coverage.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

namespace hew::study {

namespace {

using geometry::Rigid3;

struct Accumulator {
  std::string method;
  double xRot = 0, xTr = 0, zRot = 0, zTr = 0;
  int count = 0, failures = 0, coverageHits = 0, coverageTotal = 0;
  // x = cameraFromGripper, z = targetFromBase (estimate, truth).
  void add(const Rigid3& x, const Rigid3& xTrue, const Rigid3& z, const Rigid3& zTrue) {
    xRot += geometry::angleBetween(x.rotation(), xTrue.rotation()) * kDegPerRad;
    xTr += (x.translation() - xTrue.translation()).norm() / xTrue.translation().norm();
    zRot += geometry::angleBetween(z.rotation(), zTrue.rotation()) * kDegPerRad;
    zTr += (z.translation() - zTrue.translation()).norm() / zTrue.translation().norm();
    ++count;
  }
};

// §2.8's perturbation of a pose: its rotation axis moved (angle kept), its translation moved
// by `nominal` times the noise.
Rigid3 perturb(std::mt19937& rng, const Rigid3& t, const Noise& axis, const Noise& trans,
               double nominal) {
  const auto aa = geometry::axisAngleFromRotation(t.rotation());
  const Eigen::Vector3d n = (aa.axis + axis.vec(rng)).normalized();
  return {geometry::rotationFromAxisAngle(n, aa.angle), t.translation() + nominal * trans.vec(rng)};
}

void trial(const RobotWorldCase& c, std::mt19937& rng, std::vector<Accumulator>& acc) {
  const Noise axis{c.gaussian, c.axisLevelPct / 100.0};
  const Noise trans{c.gaussian, c.translationLevelPct / 100.0};
  const Rigid3 x(haarRotation(rng), 0.229 * randomDirection(rng));  // cameraFromGripper
  const Rigid3 z(haarRotation(rng), 0.768 * randomDirection(rng));  // targetFromBase
  std::vector<Rigid3> b, a;
  for (int i = 0; i < c.n; ++i) {
    b.emplace_back(haarRotation(rng),
                   Eigen::Vector3d(0.3, 0.0, 0.4) + 0.2 * randomDirection(rng));  // baseFromGripper
    a.push_back(z * b.back() * x.inverse());  // A X = Z B, A = targetFromCamera
  }
  double nominalA = 0, nominalB = 0;
  for (int i = 0; i < c.n; ++i) {
    nominalA += a[static_cast<size_t>(i)].translation().norm() / c.n;
    nominalB += b[static_cast<size_t>(i)].translation().norm() / c.n;
  }
  std::vector<handeye::PoseSample> samples;
  for (int i = 0; i < c.n; ++i) {
    const Rigid3 bi = perturb(rng, b[static_cast<size_t>(i)], axis, trans, nominalB);
    Rigid3 ai = a[static_cast<size_t>(i)];
    if (c.cameraNoise) ai = perturb(rng, ai, axis, trans, nominalA);
    samples.push_back({std::to_string(i), bi, ai.inverse()});
  }
  handeye::RobotWorldOptions o;
  // n = 3 samples whose motions may be small or nearly parallel: the study measures accuracy
  // as the thesis did, so the refusals of the interactive tool (small motions, one axis, a
  // poorly determined rotation) are off.
  o.handEye.minMotionAngleDeg = 0.0;
  o.handEye.minAxisSpreadDeg = 0.0;
  o.handEye.maxRotationSigmaDeg = 180.0;
  o.handEye.singleAxisSpreadOverNoise = 0.0;
  const auto report = handeye::solveRobotWorld(samples, o);
  for (size_t m = 0; m < 2; ++m) {
    if (!report || !report->results[m].ok) {
      ++acc[m].failures;
      continue;
    }
    const auto& res = report->results[m];
    // Eye-in-hand: handEye = gripper_from_camera = X⁻¹, world = base_from_target = Z⁻¹.
    acc[m].add(res.handEye.inverse(), x, res.world.inverse(), z);
    if (m == 1)
      detail::addCoverage(res.uncertaintyHandEye, res.handEye, x.inverse(), &acc[m].coverageHits,
                          &acc[m].coverageTotal);
  }
  const auto input = peer::robotWorldInput(samples);
  const auto& methods = peer::openCvRobotWorldMethods();
  for (size_t m = 0; m < methods.size(); ++m) {
    const auto answer = peer::solveRobotWorld(input, methods[m].method);
    if (answer)
      acc[2 + m].add(answer->cameraFromGripper, x, answer->targetFromBase, z);
    else
      ++acc[2 + m].failures;
  }
}

std::vector<RobotWorldCase> allCases() {
  std::vector<RobotWorldCase> all;
  for (bool gaussian : {false, true})
    for (int k = 1; k <= 12; ++k)
      all.push_back({gaussian ? "2.17" : "2.16", gaussian, true, 0.5 * k, 0.0, 3});
  for (bool camera : {false, true})
    for (int n = 3; n <= 8; ++n)
      all.push_back({camera ? "2.19" : "2.18", true, camera, 6.0, 2.0, n});
  return all;
}

}  // namespace

bool RobotWorldStudyOptions::check(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why != nullptr) *why = m;
    return false;
  };
  if (trials < 1 || trials > 1000000)
    return fail("trials must be from 1 to 1000000, not " + std::to_string(trials));
  if (threads < 0) return fail("threads must be ≥ 0");
  const auto all = allCases();
  for (const auto& f : figures)
    if (!detail::hasFigure(all, f))
      return fail("unknown figure '" + f + "' (" + detail::figureNames(all) + ")");
  return true;
}

namespace {

// The indices into allCases() of the cases `o` selects (an index is also a case's stream).
std::vector<std::uint32_t> selectedIndices(const std::vector<RobotWorldCase>& all,
                                           const RobotWorldStudyOptions& o) {
  std::vector<std::uint32_t> indices;
  for (std::uint32_t k = 0; k < all.size(); ++k)
    if (o.figures.empty() ||
        std::find(o.figures.begin(), o.figures.end(), all[k].figure) != o.figures.end())
      indices.push_back(k);
  return indices;
}

}  // namespace

std::vector<RobotWorldCase> robotWorldStudyCases(const RobotWorldStudyOptions& o) {
  const auto all = allCases();
  std::vector<RobotWorldCase> out;
  for (std::uint32_t k : selectedIndices(all, o)) out.push_back(all[k]);
  return out;
}

Expected<std::vector<RobotWorldStudyRow>> runRobotWorldStudy(const RobotWorldStudyOptions& o,
                                                             ProgressSink& progress,
                                                             const StopToken& stop) {
  std::string why;
  if (!o.check(&why)) return Status::invalidInput("study robot-world: " + why);
  const auto all = allCases();
  const auto indices = selectedIndices(all, o);
  std::vector<std::vector<Accumulator>> results(indices.size());
  const Status st = detail::runCases(
      indices.size(), o.threads, "study robot-world", progress, stop, [&](size_t k) {
        const RobotWorldCase& c = all[indices[k]];
        std::mt19937 rng = caseGenerator(o.seed, indices[k]);
        auto& acc = results[k];
        acc.assign(4, Accumulator{});
        acc[0].method = "zhuang-linear";
        acc[1].method = "nonlinear";
        for (size_t m = 0; m < 2; ++m) acc[2 + m].method = peer::openCvRobotWorldMethods()[m].name;
        for (int t = 0; t < o.trials; ++t) {
          if (stop.stopRequested()) return false;
          trial(c, rng, acc);
        }
        return true;
      });
  if (!st.isOk()) return st;
  std::vector<RobotWorldStudyRow> rows;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (size_t k = 0; k < indices.size(); ++k)
    for (const auto& a : results[k]) {
      RobotWorldStudyRow r;
      r.c = all[indices[k]];
      r.method = a.method;
      const double n = a.count > 0 ? a.count : nan;
      r.xRotDeg = a.xRot / n;
      r.xTrRel = a.xTr / n;
      r.zRotDeg = a.zRot / n;
      r.zTrRel = a.zTr / n;
      r.solved = a.count;
      r.failures = a.failures;
      if (a.coverageTotal > 0)
        r.coverage1SigmaX = static_cast<double>(a.coverageHits) / a.coverageTotal;
      rows.push_back(r);
    }
  return rows;
}

std::string robotWorldStudyCsv(const std::vector<RobotWorldStudyRow>& rows) {
  std::ostringstream csv;
  csv << std::setprecision(6)
      << "figure,noise,perturbed,axis_level_pct,translation_level_pct,n,method,x_rot_err_deg,"
         "x_tr_err_rel,z_rot_err_deg,z_tr_err_rel,solved,failures,coverage_1sigma_x\n";
  for (const auto& r : rows) {
    csv << r.c.figure << ',' << (r.c.gaussian ? "gaussian" : "uniform") << ','
        << (r.c.cameraNoise ? "robot+camera" : "robot") << ',' << r.c.axisLevelPct << ','
        << r.c.translationLevelPct << ',' << r.c.n << ',' << r.method << ',';
    if (r.solved > 0)
      csv << r.xRotDeg << ',' << r.xTrRel << ',' << r.zRotDeg << ',' << r.zTrRel;
    else
      csv << ",,,";
    csv << ',' << r.solved << ',' << r.failures << ',';
    if (r.coverage1SigmaX >= 0.0) csv << r.coverage1SigmaX;
    csv << '\n';
  }
  return csv.str();
}

namespace {

const RobotWorldStudyRow* find(const std::vector<RobotWorldStudyRow>& rows,
                               const std::string& figure, double level, int n,
                               const std::string& method) {
  for (const auto& r : rows)
    if (r.c.figure == figure && std::abs(r.c.axisLevelPct - level) < 1e-9 && r.c.n == n &&
        r.method == method)
      return &r;
  return nullptr;
}

std::string cell(const RobotWorldStudyRow* r) {
  if (r == nullptr || r->solved == 0) return "—";
  std::string s = md::fixed(r->xRotDeg, 2) + "° / " + md::percent(r->xTrRel) + " · " +
                  md::fixed(r->zRotDeg, 2) + "° / " + md::percent(r->zTrRel);
  if (r->failures > 0) s += " (" + std::to_string(r->failures) + " failed)";
  return s;
}

}  // namespace

std::vector<ThesisClaim> robotWorldThesisClaims(const std::vector<RobotWorldStudyRow>& rows) {
  std::vector<ThesisClaim> claims;
  for (const char* figure : {"2.16", "2.17", "2.18", "2.19"}) {
    int points = 0, better = 0, betterRotation = 0;
    for (const auto& r : rows) {
      if (r.c.figure != figure || r.method != "nonlinear") continue;
      const auto* lin = find(rows, figure, r.c.axisLevelPct, r.c.n, "zhuang-linear");
      if (lin == nullptr) continue;
      ++points;
      const bool rot = r.xRotDeg < lin->xRotDeg && r.zRotDeg < lin->zRotDeg;
      betterRotation += rot ? 1 : 0;
      better += rot && r.xTrRel < lin->xTrRel && r.zTrRel < lin->zTrRel ? 1 : 0;
    }
    if (points == 0) continue;
    const std::string f(figure), of = "/" + std::to_string(points) + " points";
    claims.push_back(thesisClaim(f + "/nonlinear-beats-linear", "Fig. " + f,
                                 "the nonlinear method is more accurate than the linear one",
                                 "better in all four errors (X, Z; rotation, translation) at " +
                                     std::to_string(better) + of + ", in both rotations at " +
                                     std::to_string(betterRotation) + of,
                                 better == points           ? ClaimVerdict::Reproduced
                                 : betterRotation == points ? ClaimVerdict::PartlyReproduced
                                                            : ClaimVerdict::NotReproduced));
    if (f != "2.18" && f != "2.19") continue;
    const auto* n3 = find(rows, figure, 6.0, 3, "nonlinear");
    const auto* n8 = find(rows, figure, 6.0, 8, "nonlinear");
    if (n3 == nullptr || n8 == nullptr) continue;
    const bool falls = n8->xRotDeg < n3->xRotDeg && n8->zRotDeg < n3->zRotDeg &&
                       n8->xTrRel < n3->xTrRel && n8->zTrRel < n3->zTrRel;
    claims.push_back(thesisClaim(f + "/errors-fall-with-n", "Fig. " + f, "the errors fall with n",
                                 "nonlinear X rotation " + md::fixed(n3->xRotDeg, 2) +
                                     "° (n = 3) → " + md::fixed(n8->xRotDeg, 2) +
                                     "° (n = 8), X translation " + md::percent(n3->xTrRel) + " → " +
                                     md::percent(n8->xTrRel),
                                 falls ? ClaimVerdict::Reproduced : ClaimVerdict::NotReproduced));
  }
  return claims;
}

std::string robotWorldStudyMarkdown(const std::vector<RobotWorldStudyRow>& rows) {
  std::ostringstream out;
  int trials = 0;
  for (const auto& r : rows) trials = std::max(trials, r.solved + r.failures);
  const char* methods[] = {"zhuang-linear", "nonlinear", "opencv-shah", "opencv-li"};
  out << "X rotation / translation error · Z rotation / translation error, " << trials
      << " configurations per point:\n\n"
      << md::row({"case", "zhuang-linear", "nonlinear", "opencv-shah", "opencv-li",
                  "1σ coverage (nonlinear X)"})
      << md::rule(6);
  struct Shown {
    const char* figure;
    const char* label;
    double level;
    int n;
  };
  const Shown shown[] = {{"2.16", "fig. 2.16 uniform 1 %, n = 3", 1.0, 3},
                         {"2.16", "fig. 2.16 uniform 6 %, n = 3", 6.0, 3},
                         {"2.17", "fig. 2.17 Gaussian 1 %, n = 3", 1.0, 3},
                         {"2.17", "fig. 2.17 Gaussian 6 %, n = 3", 6.0, 3},
                         {"2.18", "fig. 2.18 robot only, n = 3", 6.0, 3},
                         {"2.18", "fig. 2.18 robot only, n = 8", 6.0, 8},
                         {"2.19", "fig. 2.19 robot + camera, n = 3", 6.0, 3},
                         {"2.19", "fig. 2.19 robot + camera, n = 8", 6.0, 8}};
  for (const auto& s : shown) {
    const auto* nl = find(rows, s.figure, s.level, s.n, "nonlinear");
    if (nl == nullptr) continue;
    std::vector<std::string> cells = {s.label};
    for (const char* m : methods) cells.push_back(cell(find(rows, s.figure, s.level, s.n, m)));
    cells.push_back(nl->coverage1SigmaX >= 0.0 ? md::percent(nl->coverage1SigmaX, 0) : "—");
    out << md::row(cells);
  }
  out << "\nClaims of §2.10.3:\n\n" << claimsMarkdown(robotWorldThesisClaims(rows));
  return out.str();
}

}  // namespace hew::study
