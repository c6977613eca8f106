#include "pose/PoseStudySummary.h"

#include "pose/detail/StudyText.h"

#include <algorithm>
#include <sstream>
#include <tuple>

namespace hew::pose {
namespace {

using detail::fmt;
using detail::tol;

std::string cell(const std::string& s) {  // a markdown table cell: '|' escaped
  std::string out;
  for (char ch : s) {
    if (ch == '|') out += '\\';
    out += ch;
  }
  return out;
}

void claimsTable(std::ostream& md, const std::vector<PoseStudyClaim>& claims) {
  md << "| figure | thesis' claim | protocol | measured here | verdict |\n"
        "|---|---|---|---|---|\n";
  for (const PoseStudyClaim& c : claims)
    md << "| " << cell(c.figure) << " | " << cell(c.claim) << " | " << cell(c.protocol) << " | "
       << cell(c.measured) << " | " << cell(c.verdictText) << " |\n";
}

void table41(std::ostream& md, const PoseStudyNumbers& n) {
  md << "\n**Iterations against the number of points (Tab. 4.1 analogue).** Mean iterations "
        "per pose, "
     << n.rotations << " random rotations per n:\n\n"
     << "| points | Tab. 4.1 para | para, ε " << tol(n.thesisTolerance) << " | para, ε "
     << tol(n.libraryTolerance) << " | Tab. 4.1 nonlinear | nonlinear (Ceres LM) |\n"
     << "|---|---|---|---|---|---|\n";
  for (int p = 4; p <= 11; ++p)
    md << "| " << p << " | " << detail::kTable41Para[p - 4] << " | "
       << fmt("%.2f", n.pointCountCell(p, n.thesisTolerance, "paraperspective").iterations) << " | "
       << fmt("%.2f", n.pointCountCell(p, n.libraryTolerance, "paraperspective").iterations)
       << " | " << detail::kTable41Nonlinear[p - 4] << " | "
       << fmt("%.1f", n.pointCountCell(p, n.libraryTolerance, "nonlinear").iterations) << " |\n";
  const detail::ToleranceFit fit = detail::fitTable41(n);
  md << "\nThe thesis states no ε tolerance. Mean |ours − Tab. 4.1| of the paraperspective "
        "counts over n = 4..11, per tolerance:";
  for (const auto& [t, dev] : fit.deviation) md << ' ' << tol(t) << ": " << fmt("%.2f", dev) << ';';
  md << " closest: " << tol(fit.best) << ". The tolerance taken as the thesis' is "
     << tol(n.thesisTolerance)
     << (fit.best == n.thesisTolerance ? " (the closest in this run)."
                                       : " (not the closest in this run: see above).")
     << "\n";
}

void table43(std::ostream& md, const PoseStudyNumbers& n) {
  md << "\n**Coplanar iterations (Tab. 4.3 analogue).** 4 points at " << n.coplanarIterationDistance
     << "×, " << n.azimuths
     << " azimuths per elevation; thesis: weak 20, para 10, nonlinear 91. \"Converged branches\" "
        "is the thesis' N_a + N_b − 1 over the branches that converged; a branch that diverges "
        "(or cycles) is stopped and counted only in \"all run\":\n\n"
     << "| elevation | method | ε tolerance | converged branches | best branch | all run | "
        "trials with a dropped branch |\n|---|---|---|---|---|---|---|\n";
  std::vector<CoplanarIterationRow> rows = n.coplanarIterations;
  auto rank = [&](const CoplanarIterationRow& r) {
    const int m = r.method == "weak-perspective" ? 0 : r.method == "paraperspective" ? 1 : 2;
    return std::tuple(r.elevation, m, r.tolerance == n.thesisTolerance ? 0 : 1);
  };
  std::stable_sort(rows.begin(), rows.end(),
                   [&](const auto& a, const auto& b) { return rank(a) < rank(b); });
  for (const CoplanarIterationRow& r : rows)
    md << "| " << r.elevation << "° | " << r.method << " | "
       << (r.method == "nonlinear" ? std::string("—") : tol(r.tolerance)) << " | "
       << fmt("%.1f", r.cell.iterations) << " | " << fmt("%.1f", r.cell.bestBranchIterations)
       << " | " << fmt("%.1f", r.cell.iterationsRun) << " | "
       << fmt("%.0f", r.cell.droppedBranchPct) << " % |\n";
}

void notes(std::ostream& md, const PoseStudyNumbers& n) {
  md << "\n**Protocol notes.**\n\n"
     << "- ε tolerance: the accuracy runs (fig. 4.12–4.14, 4.18, 4.19, Tab. 4.2) use the library "
        "default "
     << tol(n.libraryTolerance)
     << " (the accuracy does not depend on it); the iteration counts (fig. 4.15–4.16, Tab. 4.1, "
        "Tab. 4.3) are given at "
     << tol(n.thesisTolerance) << ", taken as the thesis', and at " << tol(n.libraryTolerance)
     << ".\n"
     << "- Reference point P0: the tetrahedron's and the cube's corner (§4.10.1); for the "
        "planes the point the camera looks at, on the optical axis (§4.10.2); the "
        "nearest-centroid rule of §4.9 for the Tab. 4.1 and 4.3 analogues.\n"
     << "- Fig. 4.12a–4.13a: the raw rows (i, j, k) are not a rotation; their orientation error "
        "is θ = atan2(½‖vee(E − Eᵀ)‖, ½(tr E − 1)) with E = R_trueᵀ R_raw, which is the "
        "rotation part of the error (first order), blind to the non-orthogonality, reported "
        "apart as ‖R Rᵀ − I‖.\n"
     << "- Coplanar branches (fig. 4.8): a branch whose largest |Δε_i| fails to shrink by 1 % for "
        "10 consecutive iterations is abandoned as diverging (the thesis: \"soit on retrouve "
        "l'une des deux poses, soit le processus itératif diverge\").\n"
     << "- Verdicts: each row's rule is fixed in the code (core/pose/PoseStudy*Claims.cpp) and "
        "applied to the numbers of this run: \"reproduced\" when the claim's direction (and "
        "level, where the thesis gives one) holds everywhere it was measured, \"partly\" when "
        "only in part, \"not testable\" when the thesis states no checkable claim or the data "
        "are not available.\n";
}

}  // namespace

std::vector<PoseStudyClaim> poseStudyClaims(const PoseStudyNumbers& n) {
  std::vector<PoseStudyClaim> claims;
  detail::addPointClaims(n, claims);
  detail::addCoplanarClaims(n, claims);
  // Thesis order: the figures of section 4.10, then the tables of section 4.11.
  std::stable_partition(claims.begin(), claims.end(),
                        [](const PoseStudyClaim& c) { return c.figure.rfind("Fig.", 0) == 0; });
  claims.push_back(detail::makeClaim(
      "fig4.20-4.23-real-scenes", "Fig. 4.20–4.23",
      "real scenes: polyhedra from points and lines, a plane from 4 targets", "—", "—",
      detail::notTestable("the thesis' images and models are not available")));
  return claims;
}

const PoseStudyClaim* findClaim(const std::vector<PoseStudyClaim>& claims, const std::string& id) {
  for (const PoseStudyClaim& c : claims)
    if (c.id == id) return &c;
  return nullptr;
}

std::string poseStudySummary(const PoseStudyNumbers& n) {
  std::ostringstream md;
  const std::vector<PoseStudyClaim> claims = poseStudyClaims(n);
  int count[4] = {0, 0, 0, 0};
  for (const PoseStudyClaim& c : claims) ++count[static_cast<int>(c.verdict)];
  md << "Thesis chapter 4 (§4.10–4.11) against `handeye-workbench study pose`: " << n.rotations
     << " random rotations per distance and per point count, " << n.azimuths
     << " azimuths per elevation, seed " << n.seed << ". ε tolerance " << tol(n.thesisTolerance)
     << " is taken as the thesis' (it states none; see the fit under the Tab. 4.1 table), "
     << tol(n.libraryTolerance) << " is the library default. Verdicts: " << count[0]
     << " reproduced, " << count[1] << " partly, " << count[2] << " not reproduced, " << count[3]
     << " not testable.\n\n";
  claimsTable(md, claims);
  table41(md, n);
  table43(md, n);
  notes(md, n);
  return md.str();
}

}  // namespace hew::pose
