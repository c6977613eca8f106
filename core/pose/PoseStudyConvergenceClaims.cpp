// The claims of thesis figures 4.15–4.16 and table 4.1 against studies B and T1
// (PoseStudy.h). Every verdict is computed from the numbers by the rule written next to it.
#include "pose/detail/StudyText.h"

#include <algorithm>
#include <cmath>

namespace hew::pose::detail {
namespace {

const char* kWeak = "weak-perspective";
const char* kPara = "paraperspective";

double iterations(const PoseStudyNumbers& n, int angle, double tolerance, int d,
                  const char* method) {
  return n.convergenceCell(angle, "corner", tolerance, d, method).iterations;
}

double meanIterations(const PoseStudyNumbers& n, int angle, double tolerance, const char* method) {
  return meanOverDistances([&](int d) { return iterations(n, angle, tolerance, d, method); });
}

std::string protocolB(const PoseStudyNumbers& n) {
  return "as the thesis: tetrahedron, σ = 1 px, 13 distances × " + std::to_string(n.rotations) +
         " rotations, P0 = the corner; ε tolerance " + tol(n.thesisTolerance) +
         " (taken as the thesis', see Tab. 4.1), also " + tol(n.libraryTolerance);
}

// Fig. 4.15: fewer paraperspective iterations at 23° and 30° off axis.
PoseStudyClaim fewerIterations(const PoseStudyNumbers& n) {
  int fewer = 0;
  for (int angle : {23, 30})
    for (int d = 2; d <= 26; d += 2)
      if (iterations(n, angle, n.thesisTolerance, d, kPara) <
          iterations(n, angle, n.thesisTolerance, d, kWeak))
        ++fewer;
  std::string measured = "mean over distances, weak vs para:";
  for (double t : {n.thesisTolerance, n.libraryTolerance})
    for (int angle : {23, 30})
      measured.append(" ") +=
          std::to_string(angle) + "° " + fmt("%.1f", meanIterations(n, angle, t, kWeak)) + " vs " +
          fmt("%.1f", meanIterations(n, angle, t, kPara)) + " (" + tol(t) + ");";
  measured += " para fewer at " + std::to_string(fewer) + "/26 (angle, distance) at " +
              tol(n.thesisTolerance);
  // Rule: at every (angle, distance) → reproduced; at 20 or more → partly.
  const Verdict v = fewer == 26   ? reproduced()
                    : fewer >= 20 ? partly("at " + std::to_string(fewer) + "/26 (angle, distance)")
                                  : notReproduced("fewer at only " + std::to_string(fewer) + "/26");
  return makeClaim("fig4.15-para-fewer-iterations", "Fig. 4.15",
                   "paraperspective needs fewer iterations than weak perspective (23° and 30° "
                   "off axis)",
                   protocolB(n), measured, v);
}

// Section 4.10.1's summary: paraperspective's convergence does not depend on the off-axis angle.
PoseStudyClaim angleIndependence(const PoseStudyNumbers& n) {
  const double t = n.thesisTolerance;
  const double p0 = meanIterations(n, 23, t, kPara), p1 = meanIterations(n, 35, t, kPara);
  const double w0 = meanIterations(n, 23, t, kWeak), w1 = meanIterations(n, 35, t, kWeak);
  const double dp = 100 * (p1 - p0) / p0, dw = 100 * (w1 - w0) / w0;
  // Rule: para changes by less than 10 % and weak grows by 10 points more → reproduced;
  // weak grows more than para → partly.
  const Verdict v = std::abs(dp) < 10 && dw > dp + 10 ? reproduced()
                    : dw > dp ? partly("paraperspective changes by " + fmt("%+.0f", dp) + " % too")
                              : notReproduced("weak perspective does not degrade more");
  return makeClaim("fig4.15-angle-independence", "Fig. 4.15",
                   "the convergence of paraperspective does not depend on the position of the "
                   "reference point relative to the optical axis; weak perspective's degrades "
                   "as it moves away",
                   protocolB(n),
                   "mean iterations 23° → 35° at " + tol(t) + ": para " + fmt("%.1f", p0) + " → " +
                       fmt("%.1f", p1) + " (" + fmt("%+.0f", dp) + " %), weak " + fmt("%.1f", w0) +
                       " → " + fmt("%.1f", w1) + " (" + fmt("%+.0f", dw) + " %)",
                   v);
}

// Fig. 4.16: paraperspective converges more often very close to the camera.
PoseStudyClaim convergenceNear(const PoseStudyNumbers& n) {
  bool atLeast = true, better = false, equal = true;
  std::string measured = "converged % weak vs para:";
  for (int angle : {30, 35})
    for (int d : {2, 4}) {
      const double w =
          n.convergenceCell(angle, "corner", n.thesisTolerance, d, kWeak).convergedPct();
      const double p =
          n.convergenceCell(angle, "corner", n.thesisTolerance, d, kPara).convergedPct();
      atLeast = atLeast && p >= w;
      better = better || p >= w + 1;
      equal = equal && std::abs(p - w) < 1;
      measured.append(" ") += std::to_string(angle) + "° " + std::to_string(d) +
                              "×: " + fmt("%.1f", w) + " vs " + fmt("%.1f", p) + ";";
    }
  // Rule: para never below and at least 1 point above somewhere → reproduced.
  const Verdict v = atLeast && better ? reproduced()
                    : equal ? notTestable("both converge as often at the distances run (≥ 2×)")
                            : notReproduced("weak perspective converges more often somewhere");
  return makeClaim("fig4.16-convergence-near", "Fig. 4.16",
                   "very close to the camera (30° and 35° off axis) paraperspective converges "
                   "more often than weak perspective",
                   protocolB(n) + "; the closest distances run are 2× and 4×", measured, v);
}

double table41(const PoseStudyNumbers& n, int points, double tolerance, const char* method) {
  return n.pointCountCell(points, tolerance, method).iterations;
}

std::string protocolT1(const PoseStudyNumbers& n) {
  return "synthetic analogue of scene 1 (a real polyhedron, 11 vertices): the first n of 11 "
         "vertices of a 10 cm house-shaped polyhedron, " +
         std::to_string(n.pointCountDistanceMin) + "–" + std::to_string(n.pointCountDistanceMax) +
         "× on the axis, ±0.5 px, " + std::to_string(n.rotations) + " random rotations per n";
}

// Tab. 4.1 and section 4.12: 5–6 paraperspective iterations.
PoseStudyClaim table41Para(const PoseStudyNumbers& n) {
  int inRange = 0;
  std::string outside;
  double lo = INFINITY, hi = -INFINITY, loLib = INFINITY, hiLib = -INFINITY;
  for (int p = 4; p <= 11; ++p) {
    const double v = table41(n, p, n.thesisTolerance, kPara);
    const double lib = table41(n, p, n.libraryTolerance, kPara);
    lo = std::min(lo, v);
    hi = std::max(hi, v);
    loLib = std::min(loLib, lib);
    hiLib = std::max(hiLib, lib);
    if (v >= 4.5 && v <= 6.5)
      ++inRange;
    else
      outside += (outside.empty() ? "n = " : ", ") + std::to_string(p) + ": " + fmt("%.1f", v);
  }
  const std::string measured = "mean iterations over n = 4..11: " + fmt("%.1f", lo) + "–" +
                               fmt("%.1f", hi) + " at " + tol(n.thesisTolerance) + ", " +
                               fmt("%.1f", loLib) + "–" + fmt("%.1f", hiLib) + " at " +
                               tol(n.libraryTolerance) + " (library default)";
  // Rule: the ε tolerance is chosen on this table, so the 5–6 level is matched, not tested;
  // what is tested is the shape: the counts flat over n (max − min ≤ 1 iteration) → partly
  // reproduced at best; not flat → not reproduced.
  const std::string level = inRange == 8 ? "every n within 5–6" : outside + " outside 5–6";
  const Verdict v = hi - lo <= 1.0 ? partly("flat over n as in the thesis; the level (" + level +
                                            ") is matched through the choice of ε, not tested; " +
                                            fmt("%.1f", loLib) + "–" + fmt("%.1f", hiLib) + " at " +
                                            tol(n.libraryTolerance))
                                   : notReproduced("the counts vary by " + fmt("%.1f", hi - lo) +
                                                   " iterations over n; " + level);
  return makeClaim("tab4.1-para-iterations", "Tab. 4.1",
                   "paraperspective: 5–6 iterations for 4 to 11 points (§4.12: “4 à 6 itérations "
                   "pour des distances réalistes”)",
                   protocolT1(n) + "; ε tolerance " + tol(n.thesisTolerance) +
                       " is fitted to this table, so the level is not independent evidence",
                   measured, v);
}

// Tab. 4.1: many more nonlinear iterations, the most with 4 points.
PoseStudyClaim table41Nonlinear(const PoseStudyNumbers& n) {
  double lo = INFINITY, hi = -INFINITY, ratio = INFINITY;
  int argmax = 4;
  bool more = true;
  for (int p = 4; p <= 11; ++p) {
    const double v = table41(n, p, n.libraryTolerance, "nonlinear");
    const double para = table41(n, p, n.thesisTolerance, kPara);
    if (v > hi) argmax = p;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
    ratio = std::min(ratio, v / para);
    more = more && v > para;
  }
  const std::string range = fmt("%.1f", lo) + "–" + fmt("%.1f", hi);
  const std::string measured = "Levenberg–Marquardt iterations " + fmt("%.1f", lo) + "–" +
                               fmt("%.1f", hi) + ", the most at n = " + std::to_string(argmax) +
                               "; at least " + fmt("%.1f", ratio) + "× the paraperspective count";
  // Rule: more than para at every n, the most at n = 4, and ≥ 5× → reproduced; the first two
  // → partly.
  const Verdict v =
      more && argmax == 4 && ratio >= 5 ? reproduced()
      : more && argmax == 4
          ? partly("more iterations and the most with 4 points, but " + fmt("%.1f", ratio) +
                   "×, not 10–20×: Ceres' LM is not the thesis' optimiser")
      : more ? notReproduced("more iterations than para, but the most at n = " +
                             std::to_string(argmax) + ", not 4: the LM counts are flat, " + range)
             : notReproduced("not more iterations than para at every n");
  return makeClaim("tab4.1-nonlinear-iterations", "Tab. 4.1",
                   "the nonlinear method needs many more iterations (58–114), the most with 4 "
                   "points",
                   protocolT1(n) +
                       "; started from the first paraperspective iteration, as the "
                       "thesis",
                   measured, v);
}

}  // namespace

ToleranceFit fitTable41(const PoseStudyNumbers& n) {
  ToleranceFit fit;
  double best = INFINITY;
  for (double t : n.toleranceSweep) {
    double sum = 0;
    for (int p = 4; p <= 11; ++p) sum += std::abs(table41(n, p, t, kPara) - kTable41Para[p - 4]);
    fit.deviation.emplace_back(t, sum / 8);
    if (sum / 8 < best) {
      best = sum / 8;
      fit.best = t;
    }
  }
  return fit;
}

void addConvergenceClaims(const PoseStudyNumbers& n, std::vector<PoseStudyClaim>& claims) {
  claims.push_back(fewerIterations(n));
  claims.push_back(angleIndependence(n));
  claims.push_back(convergenceNear(n));
  claims.push_back(table41Para(n));
  claims.push_back(table41Nonlinear(n));
  claims.push_back(makeClaim("tab4.1-time", "Tab. 4.1",
                             "a computation-time gain of up to 100 over the nonlinear method", "—",
                             "—",
                             notTestable("timings are not part of this deterministic study; "
                                         "tests/bench/PoseBench.cpp measures them")));
}

}  // namespace hew::pose::detail
