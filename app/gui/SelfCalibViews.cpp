#include "gui/SelfCalibViews.h"

#include "gui/SelfCalibPanel.h"
#include "jobs/Report.h"

#include <cmath>

namespace hew::gui {

namespace {

QString num(double v, int decimals) { return QString::number(v, 'f', decimals); }

// Intrinsics: estimate, 1σ (bundle), start, and the reference (simulated truth, or the
// session's target-based intrinsics) when there is one.
QString intrinsicsTable(const SelfCalibOutcome& o,
                        const std::optional<selfcalib::TruthComparison>& cmp) {
  const auto& r = o.result;
  const std::optional<selfcalib::Intrinsics5>& ref =
      o.input.trueIntrinsics ? o.input.trueIntrinsics : o.input.targetIntrinsics;
  const bool sigma = r.bundle && r.bundle->covarianceOk;
  QString h =
      "<table border=1 cellspacing=0 cellpadding=3><tr><th>intrinsic (px)</th><th>recovered</th>";
  if (sigma) h += "<th>1σ</th>";
  h += "<th>start</th>";
  if (ref)
    h += o.input.trueIntrinsics ? "<th>truth</th><th>error (%)</th>"
                                : "<th>target-based</th><th>difference (%)</th>";
  h += "</tr>";
  const char* names[] = {"α_u", "α_v", "skew", "u_c", "v_c"};
  const auto est = r.intrinsics.vector();
  const auto start = r.startIntrinsics.vector();
  for (int k = 0; k < 5; ++k) {
    h += QString("<tr><td>%1</td><td align=right>%2</td>").arg(names[k], num(est(k), 2));
    if (sigma)
      h += QString("<td align=right>%1</td>")
               .arg(num(std::sqrt(std::max(0.0, r.bundle->covariance(k, k))), 2));
    h += QString("<td align=right>%1</td>").arg(num(start(k), 1));
    if (ref && cmp)
      h += QString("<td align=right>%1</td><td align=right>%2</td>")
               .arg(num(ref->vector()(k), 2), num(cmp->intrinsicsErrorPercent.vector()(k), 3));
    h += "</tr>";
  }
  return h + "</table>";
}

// The run's result against the truth (simulated) or the session's target-based values.
QString comparisonHtml(const SelfCalibOutcome& o, const selfcalib::TruthComparison& c) {
  QString h = QString("<p style='background:#eef4fb;padding:4px'><b>%1</b> ")
                  .arg(c.againstTruth ? "Against the simulated truth:"
                                      : "Against the session's target-based values:");
  if (c.hasCameraFromGripper)
    h += QString("camera_from_gripper rotation %1 <b>%2°</b>, translation %1 <b>%3 mm</b>; ")
             .arg(c.againstTruth ? "error" : "difference", num(c.rotationErrorDeg, 4),
                  num(c.translationErrorMm, 3));
  else
    h += "no target-based hand-eye result in the session to compare X with; ";
  if (std::isfinite(c.intrinsicsErrorPercent.alphaU))
    h += QString("α_u %1 %, α_v %2 %.")
             .arg(num(c.intrinsicsErrorPercent.alphaU, 3), num(c.intrinsicsErrorPercent.alphaV, 3));
  h += "</p>";
  if (!c.againstTruth && o.input.targetIntrinsics)
    h += QString(
             "<p><i>Target-based intrinsics from the session (%1); the run does not use them."
             "</i></p>")
             .arg(QString::fromStdString(o.input.targetIntrinsicsSource).toHtmlEscaped());
  return h;
}

QString residualsHtml(const SelfCalibOutcome& o) {
  const auto& r = o.result;
  QString h = QString("<p><b>Residuals.</b> Reprojection RMS %1 px over %2 tracks in %3 images")
                  .arg(num(r.rmsPx, 3))
                  .arg(o.input.tracks.tracks.size())
                  .arg(o.input.tracks.imageCount);
  if (r.path == "projective")
    h += QString(
             "; projective reconstruction %1 px; eq. 3.6 residual %2 (linear) → %3 "
             "(nonlinear)")
             .arg(num(r.projective.rmsPx, 3))
             .arg(r.collineation.linearResidual, 0, 'g', 3)
             .arg(r.collineation.finalResidual, 0, 'g', 3);
  if (r.bundle)
    h += QString("; Euclidean bundle %1 → %2 px in %3 iterations")
             .arg(num(r.bundle->rmsBeforePx, 3), num(r.bundle->rmsAfterPx, 3))
             .arg(r.bundle->iterations);
  return h + ".</p>";
}

}  // namespace

QString selfCalibHtml(const SelfCalibOutcome& o) {
  const auto& r = o.result;
  const auto cmp = selfcalib::compareToTruth(o.input, r);
  QString h =
      QString(
          "<p><b>%1</b> path (%2) — motions: rotation axes spread %3°, largest screw "
          "pitch %4 mm.</p>")
          .arg(r.path == "projective" ? "Projective" : "Planar",
               r.path == "projective" ? "projective reconstruction, eq. 3.6, RQ of eq. 3.16"
                                      : "homography start, Euclidean bundle",
               num(r.uniqueness.axisSpreadDeg, 1), num(r.uniqueness.largestPitchM * 1000, 1));
  if (cmp) h += comparisonHtml(o, *cmp);
  h += intrinsicsTable(o, cmp);
  if (r.intrinsics.alphaU < 0)
    h += "<p><i>α_u &lt; 0: a left-handed image frame (as in thesis Tab. 3.1).</i></p>";
  h += residualsHtml(o);
  h += QString::fromStdString(jobs::transformHtml("camera_from_gripper (X of eq. 3.4, recovered)",
                                                  r.cameraFromGripper, nullptr));
  h += QString::fromStdString(jobs::transformHtml("gripper_from_camera (recovered)",
                                                  r.cameraFromGripper.inverse(), nullptr));
  if (o.input.trueCameraFromGripper)
    h += QString::fromStdString(jobs::transformHtml("gripper_from_camera (simulated truth)",
                                                    o.input.trueCameraFromGripper->inverse(),
                                                    nullptr));
  else if (o.input.targetCameraFromGripper)
    h += QString::fromStdString(
        jobs::transformHtml("gripper_from_camera (target-based calibration of the session)",
                            o.input.targetCameraFromGripper->inverse(), nullptr));
  return h;
}

namespace {

// The projective points S_j, dehomogenised, moved and scaled so that their centroid and RMS
// radius are the metric cloud's: the upgrade of eq. 3.6 is what turns the one into the other.
std::vector<Eigen::Vector3d> projectiveCloudBeside(const std::vector<Eigen::Vector4d>& projective,
                                                   const std::vector<Eigen::Vector3d>& metric) {
  std::vector<Eigen::Vector3d> pts;
  for (const auto& p : projective)
    if (std::abs(p.w()) > 1e-12 && p.allFinite()) pts.push_back(p.head<3>() / p.w());
  if (pts.size() < 2 || metric.size() < 2) return {};
  auto centroidAndRadius = [](const std::vector<Eigen::Vector3d>& v, Eigen::Vector3d* c) {
    *c = Eigen::Vector3d::Zero();
    for (const auto& q : v) *c += q;
    *c /= static_cast<double>(v.size());
    double r2 = 0.0;
    for (const auto& q : v) r2 += (q - *c).squaredNorm();
    return std::sqrt(r2 / static_cast<double>(v.size()));
  };
  Eigen::Vector3d cp, cm;
  const double rp = centroidAndRadius(pts, &cp), rm = centroidAndRadius(metric, &cm);
  if (!(rp > 0.0) || !std::isfinite(rp)) return {};
  for (auto& q : pts) q = cm + (q - cp) * (rm / rp);
  return pts;
}

}  // namespace

widgets::SceneSnapshot selfCalibSnapshot(const SelfCalibOutcome& o) {
  widgets::SceneSnapshot s;
  s.eyeInHand = true;
  s.title = "self-calibration";
  for (size_t i = 0; i < o.input.baseFromGripper.size(); ++i) {
    widgets::SampleView v;
    v.id = i < o.input.ids.size() ? o.input.ids[i] : std::to_string(i + 1);
    v.baseFromGripper = o.input.baseFromGripper[i];
    v.hasCameraPose = false;
    s.samples.push_back(v);
  }
  const auto& c = o.result.intrinsics;
  s.camera.width = o.input.width;
  s.camera.height = o.input.height;
  s.camera.fx =
      std::abs(c.alphaU);  // the frustum's shape (a left-handed image is drawn unmirrored)
  s.camera.fy = std::abs(c.alphaV);
  s.camera.cx = c.uc;
  s.camera.cy = c.vc;
  s.cameraKnown = true;
  s.gripperFromCamera = o.result.cameraFromGripper.inverse();
  s.legend = {"spheres + axes: gripper at each robot position (base_from_gripper)",
              "frusta: camera = base_from_gripper * gripper_from_camera (recovered)",
              "orange dots: reconstructed scene points (metric, base frame)"};
  // The points are in the gripper frame of position 1 (P_j = Y₁⁻¹ S_j).
  if (!o.input.baseFromGripper.empty())
    for (const auto& p : o.result.pointsInGripper)
      s.pointsInBase.push_back(o.input.baseFromGripper[0] * p);
  s.secondaryPointsInBase = projectiveCloudBeside(o.result.projective.points, s.pointsInBase);
  if (!s.secondaryPointsInBase.empty())
    s.legend.push_back(
        "violet dots: projective reconstruction S_j, before eq. 3.6 (centred, scaled)");
  return s;
}

widgets::ChartSpec selfCalibResidualChart(const SelfCalibOutcome& o) {
  widgets::ChartSpec c;
  c.title = "Reprojection RMS per image (final values)";
  c.xTitle = "image (position i)";
  c.yTitle = "RMS (px)";
  c.integerX = true;
  widgets::ChartSeries bars;
  bars.name = "per image";
  bars.style = widgets::ChartSeries::Style::Bars;
  bars.colour = {0.45, 0.55, 0.70};
  for (size_t i = 0; i < o.result.perImageRmsPx.size(); ++i) {
    bars.x.push_back(static_cast<double>(i + 1));
    bars.y.push_back(o.result.perImageRmsPx[i]);
  }
  widgets::ChartSeries all;
  all.name = "all images";
  all.colour = {0.86, 0.12, 0.14};
  const double n = static_cast<double>(o.result.perImageRmsPx.size());
  all.x = {0.5, n + 0.5};
  all.y = {o.result.rmsPx, o.result.rmsPx};
  c.series = {bars, all};
  return c;
}

}  // namespace hew::gui
