#pragma once
// Number formatting and verdicts for the pose study's claims (internal to core/pose).

#include "pose/PoseStudySummary.h"

#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace hew::pose::detail {

// printf-style formatting of one number; "n/a" for NaN.
inline std::string fmt(const char* format, double v) {
  if (std::isnan(v)) return "n/a";
  char b[64];
  std::snprintf(b, sizeof b, format, v);
  return b;
}

// Tolerances as "1e-06".
inline std::string tol(double v) { return fmt("%.0e", v); }

struct Verdict {
  ClaimVerdict kind;
  std::string text;
};
// The verdict's name (base/ThesisClaim.h) and, but for "reproduced", why in parentheses.
inline Verdict verdictWithReason(ClaimVerdict kind, const std::string& why) {
  const std::string name = claimVerdictName(kind);
  return {kind, why.empty() ? name : name + " (" + why + ")"};
}
inline Verdict reproduced() { return verdictWithReason(ClaimVerdict::Reproduced, ""); }
inline Verdict partly(const std::string& why) {
  return verdictWithReason(ClaimVerdict::PartlyReproduced, why);
}
inline Verdict notReproduced(const std::string& why) {
  return verdictWithReason(ClaimVerdict::NotReproduced, why);
}
inline Verdict notTestable(const std::string& why) {
  return verdictWithReason(ClaimVerdict::NotTestable, why);
}

// Mean of f(d) over the 13 distances 2, 4, …, 26 of studies A and B, NaN values skipped.
inline double meanOverDistances(const std::function<double(int)>& f) {
  double s = 0;
  int n = 0;
  for (int d = 2; d <= 26; d += 2) {
    const double v = f(d);
    if (std::isfinite(v)) {
      s += v;
      ++n;
    }
  }
  return n ? s / n : NAN;
}

inline PoseStudyClaim makeClaim(std::string id, std::string figure, std::string claim,
                                std::string protocol, std::string measured, const Verdict& v) {
  return {std::move(id),
          std::move(figure),
          std::move(claim),
          std::move(protocol),
          std::move(measured),
          v.kind,
          v.text};
}

// Thesis Tab. 4.1: paraperspective and nonlinear iterations for 4..11 points.
inline constexpr int kTable41Para[8] = {5, 5, 6, 5, 6, 6, 6, 6};
inline constexpr int kTable41Nonlinear[8] = {114, 67, 66, 66, 58, 82, 78, 78};

// The mean |ours − Tab. 4.1| of the paraperspective counts over n = 4..11 at each tolerance of
// the sweep, and the tolerance where it is smallest (the first of equals).
struct ToleranceFit {
  std::vector<std::pair<double, double>> deviation;  // (tolerance, mean |Δ|)
  double best = NAN;
};
ToleranceFit fitTable41(const PoseStudyNumbers& numbers);

// Figures 4.12–4.14 (PoseStudyClaims.cpp), 4.15–4.16 and Tab. 4.1
// (PoseStudyConvergenceClaims.cpp), 4.18–4.19 and Tab. 4.2–4.3 (PoseStudyCoplanarClaims.cpp).
void addPointClaims(const PoseStudyNumbers& numbers, std::vector<PoseStudyClaim>& claims);
void addConvergenceClaims(const PoseStudyNumbers& numbers, std::vector<PoseStudyClaim>& claims);
void addCoplanarClaims(const PoseStudyNumbers& numbers, std::vector<PoseStudyClaim>& claims);

}  // namespace hew::pose::detail
