// The claims of thesis figures 4.12–4.16 and table 4.1 against studies A, B and T1
// (PoseStudy.h). Every verdict is computed from the numbers by the rule written next to it.
#include "pose/detail/StudyText.h"

#include <algorithm>
#include <cmath>

namespace hew::pose::detail {
namespace {

const char* kTetra = "tetrahedron";
const char* kGauss = "gauss-1px";
const char* kWeak = "weak-perspective";
const char* kPara = "paraperspective";
const char* kRaw = "paraperspective-raw-rows";
const char* kEach = "paraperspective-orthogonal";
const char* kNonlinear = "nonlinear";

double orientation(const PoseStudyNumbers& n, const char* object, const char* noise, int d,
                   const char* method) {
  return n.accuracyCell(object, noise, d, method).orientationDeg;
}

std::string protocolA(const PoseStudyNumbers& n, const char* object) {
  return std::string("as the thesis: ") + object + ", σ = 1 px, 13 distances 2–26×, " +
         std::to_string(n.rotations) + " rotations each, P0 = the corner; ε tolerance " +
         tol(n.libraryTolerance) + " (library default)";
}

// Weak perspective and paraperspective give the same error curves (section 4.10.1).
PoseStudyClaim weakEqualsPara(const PoseStudyNumbers& n) {
  double worst = 0;
  int worstD = 0;
  for (int d = 2; d <= 26; d += 2) {
    const PoseStudyCell& w = n.accuracyCell(kTetra, kGauss, d, kWeak);
    const PoseStudyCell& p = n.accuracyCell(kTetra, kGauss, d, kPara);
    for (double rel : {std::abs(w.orientationDeg - p.orientationDeg) / p.orientationDeg,
                       std::abs(w.positionRel - p.positionRel) / p.positionRel})
      if (rel > worst) {
        worst = rel;
        worstD = d;
      }
  }
  auto mean = [&](const char* m) {
    return meanOverDistances([&](int d) { return orientation(n, kTetra, kGauss, d, m); });
  };
  const std::string measured = "orientation, mean over distances: " + fmt("%.3f", mean(kWeak)) +
                               "° weak, " + fmt("%.3f", mean(kPara)) +
                               "° para; largest relative difference (orientation or position) " +
                               fmt("%.1f", 100 * worst) + " % at " + std::to_string(worstD) + "×";
  // Rule: every distance within 5 % → reproduced; within 15 % → partly.
  const Verdict v = worst <= 0.05 ? reproduced()
                    : worst <= 0.15
                        ? partly("they differ by up to " + fmt("%.0f", 100 * worst) + " %")
                        : notReproduced("they differ by up to " + fmt("%.0f", 100 * worst) + " %");
  return makeClaim("fig4.12-weak-equals-para", "Fig. 4.12",
                   "“L'algorithme perspective faible fournit les mêmes courbes d'erreur que "
                   "l'algorithme para-perspective”: weak perspective is as accurate as "
                   "paraperspective",
                   protocolA(n, kTetra), measured, v);
}

// Fig. 4.12b at 6×: 0.6 % for both linear methods, 0.53 % nonlinear.
PoseStudyClaim positionAtSix(const PoseStudyNumbers& n) {
  const double w = 100 * n.accuracyCell(kTetra, kGauss, 6, kWeak).positionRel;
  const double p = 100 * n.accuracyCell(kTetra, kGauss, 6, kPara).positionRel;
  const double nl = 100 * n.accuracyCell(kTetra, kGauss, 6, kNonlinear).positionRel;
  // Rule: the levels within ±25 % of the thesis' and nonlinear below both linear methods.
  const bool levels =
      std::abs(w - 0.6) <= 0.15 && std::abs(p - 0.6) <= 0.15 && std::abs(nl - 0.53) <= 0.1325;
  const bool order = nl < w && nl < p;
  const Verdict v = levels && order ? reproduced()
                    : order  ? partly("the order holds, the levels are off by more than 25 %")
                    : levels ? partly("the levels match, the nonlinear method is not the best")
                             : notReproduced("neither the levels nor the order");
  return makeClaim("fig4.12b-position-6x", "Fig. 4.12b",
                   "at 6× the size, position error 0.6 % (0.37 cm) for both linear methods, "
                   "0.53 % (0.33 cm) for the nonlinear one",
                   protocolA(n, kTetra),
                   fmt("%.2f", w) + " % weak, " + fmt("%.2f", p) + " % para, " + fmt("%.2f", nl) +
                       " % nonlinear",
                   v);
}

// The nonlinear method is the most accurate in orientation (figures 4.12a, 4.13a).
PoseStudyClaim nonlinearBest(const PoseStudyNumbers& n, const char* object, const char* id,
                             const char* figure) {
  int below = 0;
  for (int d = 2; d <= 26; d += 2)
    if (orientation(n, object, kGauss, d, kNonlinear) < orientation(n, object, kGauss, d, kPara))
      ++below;
  auto mean = [&](const char* m) {
    return meanOverDistances([&](int d) { return orientation(n, object, kGauss, d, m); });
  };
  const std::string measured = "nonlinear below para at " + std::to_string(below) +
                               "/13 distances; mean " + fmt("%.3f", mean(kNonlinear)) + "° vs " +
                               fmt("%.3f", mean(kPara)) + "° (OpenCV SQPNP " +
                               fmt("%.3f", mean("opencv-sqpnp")) + "°)";
  // Rule: at every distance → reproduced; at 9 or more → partly.
  const Verdict v = below == 13 ? reproduced()
                    : below >= 9
                        ? partly("at " + std::to_string(below) + "/13 distances")
                        : notReproduced("below at only " + std::to_string(below) + "/13 distances");
  return makeClaim(id, figure,
                   "the nonlinear method (dashed) is the most accurate in orientation; the "
                   "linear methods are close (§4.12: “comparable”)",
                   protocolA(n, object), measured, v);
}

// Section 4.7: orthogonalising at every iteration improves on the raw rows (figs. 4.12a, 4.13a).
PoseStudyClaim orthogonalisation(const PoseStudyNumbers& n, const char* object, const char* id,
                                 const char* figure) {
  int better = 0, worse = 0, bestD = 0;
  double best = 0;
  for (int d = 2; d <= 26; d += 2) {
    const PairedRow* p = n.pairedRow(object, kGauss, d);
    if (!p) continue;
    const double rel = p->meanDifferenceDeg / orientation(n, object, kGauss, d, kRaw);
    const bool significant = std::abs(p->meanDifferenceDeg) > 2 * p->standardErrorDeg;
    if (significant && rel > 0.01) ++better;
    if (significant && rel < -0.01) ++worse;
    if (rel > best) {
      best = rel;
      bestD = d;
    }
  }
  auto mean = [&](auto f) { return meanOverDistances(f); };
  const double raw = mean([&](int d) { return orientation(n, object, kGauss, d, kRaw); });
  const double each = mean([&](int d) { return orientation(n, object, kGauss, d, kEach); });
  const double once = mean([&](int d) { return orientation(n, object, kGauss, d, kPara); });
  const double defect =
      mean([&](int d) { return n.accuracyCell(object, kGauss, d, kRaw).orthogonalityDefect; });
  const std::string measured =
      "mean over distances: raw rows " + fmt("%.3f", raw) + "°, each iteration " +
      fmt("%.3f", each) + "° (orthogonalised once, the library default: " + fmt("%.3f", once) +
      "°); each iteration better by > 1 % and > 2 SE (paired) at " + std::to_string(better) +
      "/13 distances, worse at " + std::to_string(worse) + "; largest gain " +
      fmt("%.1f", 100 * best) + " % (" + std::to_string(bestD) + "×); raw rows' ‖RRᵀ − I‖ " +
      fmt("%.4f", defect);
  // Rule: better at 10 or more distances → reproduced; at some → partly; otherwise not.
  const Verdict v = better >= 10  ? reproduced()
                    : better >= 1 ? partly("better at " + std::to_string(better) + "/13 distances")
                    : worse >= 1  ? notReproduced("the raw rows are as accurate or better")
                                  : notReproduced("no measurable difference at any distance");
  return makeClaim(id, figure,
                   "§4.7: orthogonalising (i, j, k) at every iteration makes the converged "
                   "rotation more precise (“la rotation trouvée à la convergence serait plus "
                   "précise”; dotted curve)",
                   protocolA(n, object) +
                       "; the thesis' raw rows against orthogonalised at every iteration, the "
                       "raw matrix's error from R_trueᵀR_raw (trace and antisymmetric part)",
                   measured, v);
}

// Section 4.12: more points shrink the linear/nonlinear gap (fig. 4.13 against 4.12).
PoseStudyClaim morePointsGap(const PoseStudyNumbers& n) {
  auto ratio = [&](const char* object) {
    return meanOverDistances([&](int d) {
      return orientation(n, object, kGauss, d, kPara) /
             orientation(n, object, kGauss, d, kNonlinear);
    });
  };
  const double cube = ratio("cube"), tetra = ratio(kTetra);
  // Rule: the ratio falls by more than 0.03 → reproduced; rises by more → contradicted.
  const Verdict v = cube < tetra - 0.03 ? reproduced()
                    : cube > tetra + 0.03
                        ? notReproduced("the gap is larger with 8 points than with 4")
                        : notReproduced("the gap does not change with the number of points");
  return makeClaim("fig4.13-more-points-gap", "Fig. 4.13",
                   "§4.12: the accuracy gap between the linear and the nonlinear methods can "
                   "shrink with more points (“si le nombre des primitives est assez grand”)",
                   protocolA(n, "cube") + "; compared with the tetrahedron",
                   "para/nonlinear orientation error ratio, mean over distances: cube (8 points) " +
                       fmt("%.2f", cube) + ", tetrahedron (4 points) " + fmt("%.2f", tetra),
                   v);
}

// Section 4.8 / fig. 4.14a: principal-point errors weigh less far away.
PoseStudyClaim principalPoint(const PoseStudyNumbers& n) {
  const char* noise = "centre-15pct";
  auto err = [&](int d) { return orientation(n, kTetra, noise, d, kPara); };
  const double nearErr = (err(2) + err(4) + err(6)) / 3, farErr = (err(22) + err(24) + err(26)) / 3;
  const double r = farErr / nearErr;
  // The rotation a principal-point error mimics: E‖Δc‖/f for Δc uniform in [−a, a]²,
  // E‖Δc‖ = a (√2 + asinh 1) / 3, a = 15 % of 256 px, f = 800 px.
  const double a = 0.15 * 256.0;
  const double mimic = a * (std::sqrt(2.0) + std::asinh(1.0)) / 3.0 / 800.0 * 180.0 / M_PI;
  const std::string measured = "para: " + fmt("%.2f", err(2)) + "° (2×), " + fmt("%.2f", err(6)) +
                               "° (6×), " + fmt("%.2f", err(20)) + "° (20×), " +
                               fmt("%.2f", err(26)) + "° (26×); far (22–26×) / near (2–6×) " +
                               fmt("%.2f", r) + "; nonlinear " +
                               fmt("%.2f", orientation(n, kTetra, noise, 6, kNonlinear)) +
                               "° (6×); E‖Δc‖/f = " + fmt("%.2f", mimic) + "°";
  // Rule: the far error at most 0.8 of the near error → reproduced; below 0.95 → partly.
  const Verdict v = r <= 0.8 ? reproduced()
                    : r < 0.95
                        ? partly("the error falls by only " + fmt("%.0f", 100 * (1 - r)) + " %")
                        : notReproduced(
                              "flat: a principal-point error acts as a camera rotation of "
                              "about ‖Δc‖/f, which does not fade with the distance");
  return makeClaim("fig4.14a-principal-point", "Fig. 4.14a",
                   "§4.8: the influence of (u_c, v_c) errors is weighted by ε_i, so it is "
                   "minimal far away and large close to the camera",
                   "as the thesis: (u_c, v_c) ±15 % uniform, no image noise, tetrahedron, "
                   "P0 = the corner, " +
                       std::to_string(n.rotations) + " rotations per distance",
                   measured, v);
}

PoseStudyClaim otherCalibration(const PoseStudyNumbers& n) {
  std::string measured = "at 6×, para / nonlinear: ";
  const char* noises[] = {"focal-10pct", "uniform-0.5px+centre-15pct",
                          "uniform-1px+all-intrinsics"};
  const char* labels[] = {"(b) ", "; (c) ", "; (d) "};
  for (int i = 0; i < 3; ++i)
    measured += labels[i] + fmt("%.2f", orientation(n, kTetra, noises[i], 6, kPara)) + "° / " +
                fmt("%.2f", orientation(n, kTetra, noises[i], 6, kNonlinear)) + "°";
  return makeClaim("fig4.14b-d", "Fig. 4.14b–d",
                   "(α_u, α_v) ±10 %; image noise with (u_c, v_c) or with all four intrinsics",
                   "as the thesis (the same noise as fig. 4.14a–b, ±0.5 / ±1 px uniform)", measured,
                   notTestable("the text states no claim about these curves"));
}

}  // namespace

void addPointClaims(const PoseStudyNumbers& n, std::vector<PoseStudyClaim>& claims) {
  claims.push_back(weakEqualsPara(n));
  claims.push_back(positionAtSix(n));
  claims.push_back(nonlinearBest(n, kTetra, "fig4.12-nonlinear-best", "Fig. 4.12a"));
  claims.push_back(orthogonalisation(n, kTetra, "fig4.12a-orthogonalisation", "Fig. 4.12a"));
  claims.push_back(nonlinearBest(n, "cube", "fig4.13-nonlinear-best", "Fig. 4.13a"));
  claims.push_back(orthogonalisation(n, "cube", "fig4.13a-orthogonalisation", "Fig. 4.13a"));
  claims.push_back(morePointsGap(n));
  claims.push_back(principalPoint(n));
  claims.push_back(otherCalibration(n));
  addConvergenceClaims(n, claims);
}

}  // namespace hew::pose::detail
