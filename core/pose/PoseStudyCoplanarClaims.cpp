// The claims of thesis figures 4.18–4.19 and tables 4.2–4.3 against studies C, D and T3
// (PoseStudy.h). Every verdict is computed from the numbers by the rule written next to it.
#include "pose/detail/StudyText.h"

#include <algorithm>
#include <cmath>

namespace hew::pose::detail {
namespace {

const char* kWeak = "weak-perspective";
const char* kPara = "paraperspective";
const char* kNonlinear = "nonlinear";
const int kDistances[] = {4, 8, 16};

std::string protocolC(const PoseStudyNumbers& n) {
  return "as the thesis: 8 coplanar points in a 10 cm square, 4/8/16×, 17 elevations × " +
         std::to_string(n.azimuths) +
         " azimuths, ±0.5 px, P0 = the origin the camera looks at; ε tolerance " +
         tol(n.libraryTolerance);
}

double meanOverElevations(const PoseStudyNumbers& n, int d, const char* method, int from = 10,
                          int to = 90) {
  double s = 0;
  int k = 0;
  for (int el = from; el <= to; el += 5) {
    s += n.coplanarCell(d, el, method).orientationDeg;
    ++k;
  }
  return s / k;
}

// Fig. 4.18: large orientation errors facing the plane, small at grazing views.
PoseStudyClaim facingErrors(const PoseStudyNumbers& n) {
  bool direction = true;
  double largest = 0;
  std::string measured = "para at 90° vs 10–20° elevation:";
  for (int d : kDistances) {
    const double face = n.coplanarCell(d, 90, kPara).orientationDeg;
    const double graze = meanOverElevations(n, d, kPara, 10, 20);
    direction = direction && face > 2 * graze;
    largest = std::max(largest, face);
    measured.append(" ") +=
        std::to_string(d) + "×: " + fmt("%.2f", face) + "° vs " + fmt("%.2f", graze) + "°;";
  }
  measured +=
      " nonlinear at 90°: " + fmt("%.2f", n.coplanarCell(4, 90, kNonlinear).orientationDeg) +
      "° (4×), IPPE " + fmt("%.2f", n.coplanarCell(4, 90, "opencv-ippe").orientationDeg) + "° (4×)";
  // Rule: facing > 2 × grazing at every distance and the largest ≥ 5° → reproduced.
  const Verdict v = direction && largest >= 5 ? reproduced()
                    : direction
                        ? partly("the largest error is " + fmt("%.1f", largest) + "°, not ≈ 10°")
                        : notReproduced("facing errors are not the largest everywhere");
  return makeClaim("fig4.18-facing", "Fig. 4.18",
                   "orientation errors can be very large (10°) when the camera faces the plane, "
                   "small at grazing views",
                   protocolC(n), measured, v);
}

// Fig. 4.18: facing the plane, position is less sensitive than orientation.
PoseStudyClaim facingPosition(const PoseStudyNumbers& n) {
  int holds = 0;
  std::string measured = "facing/grazing error ratio, orientation vs position:";
  for (int d : kDistances) {
    const PoseStudyCell& face = n.coplanarCell(d, 90, kPara);
    double graze = 0, grazePos = 0;
    for (int el : {10, 15, 20}) {
      graze += n.coplanarCell(d, el, kPara).orientationDeg / 3;
      grazePos += n.coplanarCell(d, el, kPara).positionRel / 3;
    }
    const double ro = face.orientationDeg / graze, rp = face.positionRel / grazePos;
    if (rp < ro) ++holds;
    measured.append(" ") += std::to_string(d) + "×: " + fmt("%.1f", ro) + " vs " + fmt("%.1f", rp) +
                            " (" + fmt("%.2f", 100 * face.positionRel) + " % at 90°);";
  }
  // Rule: the position ratio below the orientation ratio at every distance → reproduced.
  const Verdict v = holds == 3   ? reproduced()
                    : holds >= 1 ? partly("at " + std::to_string(holds) + "/3 distances")
                                 : notReproduced("the position degrades as much");
  return makeClaim("fig4.18-position", "Fig. 4.18",
                   "facing the plane, the position is less sensitive to image noise than the "
                   "orientation",
                   protocolC(n), measured, v);
}

// Fig. 4.18: the linear iteration is as accurate as the nonlinear method.
PoseStudyClaim linearAsNonlinear(const PoseStudyNumbers& n) {
  int holds = 0, cells = 0;
  std::string measured = "mean over elevations, para vs nonlinear:", worstText;
  double worst = 0;
  for (int d : kDistances) {
    const double p = meanOverElevations(n, d, kPara), nl = meanOverElevations(n, d, kNonlinear);
    if (p <= 1.25 * nl) ++holds;
    measured.append(" ") +=
        std::to_string(d) + "×: " + fmt("%.2f", p) + "° vs " + fmt("%.2f", nl) + "°;";
    for (int el = 10; el <= 90; el += 5) {
      const double a = n.coplanarCell(d, el, kPara).orientationDeg;
      const double b = n.coplanarCell(d, el, kNonlinear).orientationDeg;
      if (a <= 1.25 * b) ++cells;
      if (a - b > worst) {
        worst = a - b;
        worstText = std::to_string(d) + "×, " + std::to_string(el) + "°: " + fmt("%.2f", a) +
                    "° vs " + fmt("%.2f", b) + "°";
      }
    }
  }
  measured += " within 25 % at " + std::to_string(cells) +
              "/51 (distance, elevation); largest gap " + worstText;
  // Rule: para within 25 % of nonlinear (mean over elevations) at every distance → reproduced;
  // within 25 % at some distance or at half of the (distance, elevation) cells → partly.
  const std::string where = std::to_string(cells) + "/51 (distance, elevation)";
  const Verdict v = holds == 3                  ? reproduced()
                    : holds >= 1 || cells >= 26 ? partly("within 25 % at " + std::to_string(holds) +
                                                         "/3 distances on average and at " + where)
                                                : notReproduced("within 25 % at only " + where);
  return makeClaim("fig4.18-linear-as-nonlinear", "Fig. 4.18",
                   "the linear iteration's accuracy is comparable to the nonlinear method's "
                   "(the constraints are enforced at every step)",
                   protocolC(n), measured, v);
}

double meanPct(const PoseStudyNumbers& n, double noise, int d, const char* method, int from = 10,
               int to = 90) {
  double s = 0;
  int k = 0;
  for (int el = from; el <= to; el += 5) {
    s += n.ambiguityPct(noise, d, el, method);
    ++k;
  }
  return s / k;
}

std::string protocolD(const PoseStudyNumbers& n) {
  return "as the thesis: 4 coplanar points (10 cm square), 4/8/16×, 17 elevations × " +
         std::to_string(n.azimuths) +
         " azimuths, uniform ±0.5 / ±1 px, acceptable = every residual below the noise "
         "amplitude, P0 = the corner on the optical axis; ε tolerance " +
         tol(n.libraryTolerance);
}

std::string pctLine(const PoseStudyNumbers& n, const char* method) {
  std::string s;
  for (double noise : {0.5, 1.0}) {
    s += (noise == 0.5 ? "±0.5 px " : "; ±1 px ");
    for (int d : kDistances)
      s += fmt("%.0f", meanPct(n, noise, d, method)) + (d == 16 ? " % at 4/8/16×" : "/");
  }
  return s;
}

// Fig. 4.19: two acceptable poses are more likely far away, and with more noise.
PoseStudyClaim ambiguityFar(const PoseStudyNumbers& n) {
  int holds = 0;
  for (double noise : {0.5, 1.0}) {
    const double p4 = meanPct(n, noise, 4, kPara), p8 = meanPct(n, noise, 8, kPara);
    if (meanPct(n, noise, 16, kPara) > p4 + 5 && p8 >= p4) ++holds;
  }
  // Rule: at 16× 5 points above 4× (and 8× not below 4×) at both noise levels → reproduced.
  const Verdict v = holds == 2   ? reproduced()
                    : holds == 1 ? partly("at one noise level")
                                 : notReproduced("not more likely far away");
  return makeClaim("fig4.19-far", "Fig. 4.19",
                   "two acceptable poses are more likely when the distance over the object's "
                   "depth (1/ε) is large",
                   protocolD(n), "para, mean over elevations: " + pctLine(n, kPara), v);
}

PoseStudyClaim ambiguityNoise(const PoseStudyNumbers& n) {
  int atLeast = 0, above = 0;
  for (int d : kDistances) {
    const double lo = meanPct(n, 0.5, d, kPara), hi = meanPct(n, 1.0, d, kPara);
    if (hi >= lo) ++atLeast;
    if (hi > lo + 5) ++above;
  }
  // Rule: ±1 px never below ±0.5 px and 5 points above at one distance at least → reproduced.
  const Verdict v = atLeast == 3 && above >= 1 ? reproduced()
                    : above >= 1 ? partly("more likely with more noise at some distances only")
                                 : notReproduced("not more likely with more noise");
  return makeClaim("fig4.19-noise", "Fig. 4.19",
                   "more image noise, more ambiguity (remedy: extract the points more precisely "
                   "or use more points)",
                   protocolD(n),
                   "para: " + pctLine(n, kPara) + " (IPPE: " + pctLine(n, "opencv-ippe") + ")", v);
}

// Fig. 4.19: the percentages are the same for both linear methods (P0 on the optical axis).
PoseStudyClaim ambiguityWeakEqualsPara(const PoseStudyNumbers& n) {
  const AmbiguityAgreement& a = n.agreement;
  double worst = 0;
  for (double noise : {0.5, 1.0})
    for (int d : kDistances)
      for (int el = 10; el <= 90; el += 5)
        worst = std::max(worst, std::abs(n.ambiguityPct(noise, d, el, kWeak) -
                                         n.ambiguityPct(noise, d, el, kPara)));
  const double onAxis = a.bothSolved ? 100.0 * a.referenceOnAxis / a.bothSolved : NAN;
  const double same = a.trials ? 100.0 * a.sameVerdict / a.trials : NAN;
  const std::string measured =
      "P0 = the on-axis corner in " + fmt("%.1f", onAxis) + " % of the " +
      std::to_string(a.bothSolved) + " trials both solved (of " + std::to_string(a.trials) +
      "); same verdict in " + fmt("%.2f", same) + " %; best poses differ by " +
      fmt("%.1e", a.meanPoseDifferenceDeg) + "° on average (max " +
      fmt("%.1e", a.maxPoseDifferenceDeg) + "°; " + std::to_string(a.differentBest) +
      " trials > 1° apart: the other branch ranked first); largest difference of the percentages " +
      fmt("%.1f", worst) + " points";
  // Rule: P0 always on the axis, ≥ 99 % same verdicts, percentages within 2 points (or one
  // trial of an elevation) → reproduced.
  const double oneTrial = n.azimuths > 0 ? 100.0 / n.azimuths : 0.0;
  std::string why;
  if (!(onAxis == 100)) why += "P0 on the axis in " + fmt("%.1f", onAxis) + " % only; ";
  if (!(same >= 99)) why += "the verdicts agree in " + fmt("%.1f", same) + " % only; ";
  if (!(worst <= std::max(2.0, oneTrial) + 1e-9))
    why += "the percentages differ by up to " + fmt("%.1f", worst) + " points; ";
  if (!why.empty()) why.resize(why.size() - 2);
  const Verdict v = why.empty() ? reproduced() : same >= 95 ? partly(why) : notReproduced(why);
  return makeClaim("fig4.19-weak-equals-para", "Fig. 4.19",
                   "the percentages hold for both linear methods, “puisque le point de référence "
                   "appartient à l'axe optique”",
                   protocolD(n), measured, v);
}

PoseStudyClaim ambiguityFacing(const PoseStudyNumbers& n) {
  int holds = 0;
  std::string measured = "8×, 75–90° vs 10–60° elevation:";
  for (const char* m : {kWeak, kPara})
    for (double noise : {0.5, 1.0}) {
      const double face = meanPct(n, noise, 8, m, 75, 90), rest = meanPct(n, noise, 8, m, 10, 60);
      if (face > rest + 5) ++holds;
      measured += std::string(" ") + (m == kWeak ? "weak" : "para") + " ±" + fmt("%g", noise) +
                  " px " + fmt("%.0f", face) + " vs " + fmt("%.0f", rest) + " %;";
    }
  // Rule: near-frontal 5 points above the rest for both methods at both noise levels.
  const Verdict v = holds == 4   ? reproduced()
                    : holds >= 1 ? partly("in " + std::to_string(holds) + "/4 method × noise cases")
                                 : notReproduced("not more likely near frontal views");
  return makeClaim("fig4.19-medium-facing", "Fig. 4.19",
                   "at medium distance ambiguity becomes likely when the plane is nearly parallel "
                   "to the image plane (weak) or perpendicular to the translation (para); with "
                   "P0 on the axis the two coincide",
                   protocolD(n), measured, v);
}

std::string protocolT3(const PoseStudyNumbers& n) {
  return "synthetic analogue of scene 3 (a real image of 4 target centres, pose not given): a "
         "10 cm square at " +
         std::to_string(n.coplanarIterationDistance) + "×, elevations 30/60/80° × " +
         std::to_string(n.azimuths) +
         " azimuths, camera aimed at the centre (P0 = a corner, off axis), ±0.5 px";
}

// Tab. 4.2: nearly equal residuals, weak = para, zero at P0 for the linear methods.
PoseStudyClaim table42(const PoseStudyNumbers& n) {
  double r[3] = {0, 0, 0}, ref[2] = {0, 0};
  const char* methods[3] = {kWeak, kPara, kNonlinear};
  for (int el : {30, 60, 80})
    for (int m = 0; m < 3; ++m) {
      const PoseStudyCell& c = n.coplanarIterationCell(el, n.libraryTolerance, methods[m]);
      r[m] += c.residualPx / 3;
      if (m < 2) ref[m] += c.referenceResidualPx / 3;
    }
  const bool zero = ref[0] < 1e-6 && ref[1] < 1e-6;
  const bool equal = std::abs(r[0] - r[1]) <= 0.05 * r[1];
  const bool close = std::max(r[0], r[1]) <= 1.25 * r[2];
  std::string failed;
  if (!zero) failed += "P0's residual is not 0; ";
  if (!equal) failed += "weak ≠ para; ";
  if (!close) failed += "the linear residuals exceed the nonlinear one by more than 25 %; ";
  if (!failed.empty()) failed.resize(failed.size() - 2);
  // Rule: all three conditions → reproduced; one or two → partly.
  const int ok = int(zero) + int(equal) + int(close);
  const Verdict v = ok == 3 ? reproduced() : ok >= 1 ? partly(failed) : notReproduced(failed);
  return makeClaim("tab4.2-residuals", "Tab. 4.2",
                   "the residuals of the three methods are nearly equal (mean 0.025, 0.025, "
                   "0.026 px); weak = para; P0's residual is 0 for both linear methods",
                   protocolT3(n) + "; ε tolerance " + tol(n.libraryTolerance),
                   "mean residual per point " + fmt("%.3f", r[0]) + " / " + fmt("%.3f", r[1]) +
                       " / " + fmt("%.3f", r[2]) + " px (weak / para / nonlinear); at P0 " +
                       fmt("%.1e", ref[0]) + " / " + fmt("%.1e", ref[1]) + " px",
                   v);
}

// Tab. 4.3: paraperspective converges best.
PoseStudyClaim table43(const PoseStudyNumbers& n) {
  int holds = 0;
  std::string measured = "converged-branch iterations (N_a + N_b − 1) weak / para / nonlinear at " +
                         tol(n.thesisTolerance) + ":";
  for (int el : {30, 60, 80}) {
    const double w = n.coplanarIterationCell(el, n.thesisTolerance, kWeak).iterations;
    const double p = n.coplanarIterationCell(el, n.thesisTolerance, kPara).iterations;
    const double nl = n.coplanarIterationCell(el, n.libraryTolerance, kNonlinear).iterations;
    if (p < w && p < nl) ++holds;
    measured.append(" ") += std::to_string(el) + "°: " + fmt("%.1f", w) + " / " + fmt("%.1f", p) +
                            " / " + fmt("%.1f", nl) + ";";
  }
  measured += " (per branch, both tolerances: table below)";
  // Rule: para fewest at all three elevations → reproduced; at one or two → partly.
  const Verdict v = holds == 3 ? reproduced()
                    : holds >= 1
                        ? partly("para fewest at " + std::to_string(holds) + "/3 elevations")
                        : notReproduced("para is not the fastest at any elevation");
  return makeClaim("tab4.3-para-fewest", "Tab. 4.3",
                   "paraperspective converges best: 4 coplanar points need 20 (weak), 10 (para), "
                   "91 (nonlinear) iterations",
                   protocolT3(n) + "; ε tolerance " + tol(n.thesisTolerance) +
                       " (assumed); diverging branches are stopped and not counted",
                   measured, v);
}

}  // namespace

void addCoplanarClaims(const PoseStudyNumbers& n, std::vector<PoseStudyClaim>& claims) {
  claims.push_back(facingErrors(n));
  claims.push_back(facingPosition(n));
  claims.push_back(linearAsNonlinear(n));
  claims.push_back(ambiguityFar(n));
  claims.push_back(ambiguityNoise(n));
  claims.push_back(ambiguityWeakEqualsPara(n));
  claims.push_back(ambiguityFacing(n));
  claims.push_back(table42(n));
  claims.push_back(table43(n));
}

}  // namespace hew::pose::detail
