// The markdown summary of the hand-eye study: tables and the thesis' claims, each with the
// verdict computed from the rows (README "Studies" is this text, regenerated).
#include "study/HandEyeStudy.h"
#include "study/StudyMarkdown.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace hew::study {

namespace {

const HandEyeStudyRow* find(const std::vector<HandEyeStudyRow>& rows, HandEyeProtocol p,
                            const std::string& figure, double level, int n,
                            const std::string& method, bool halfTurn = false) {
  for (const auto& r : rows)
    if (r.c.protocol == p && r.c.figure == figure && std::abs(r.c.levelPct - level) < 1e-9 &&
        r.c.n == n && r.method == method && r.c.xHalfTurn == halfTurn)
      return &r;
  return nullptr;
}

std::string cell(const HandEyeStudyRow* r) {
  if (r == nullptr) return "";
  std::string s = md::fixed(r->eRot, 4) + " / " + md::percent(r->eTrRel);
  if (r->failures > 0) s += " (" + std::to_string(r->failures) + " failed)";
  return s;
}

// The better of the two two-step methods (Tsai–Lenz, quaternion) in each error.
struct TwoStep {
  double eRot, eTr;
};
TwoStep twoStep(const HandEyeStudyRow* tsai, const HandEyeStudyRow* quat) {
  return {std::min(tsai->eRot, quat->eRot), std::min(tsai->eTrRel, quat->eTrRel)};
}

const char* const kMotionMethods[] = {"tsai-lenz", "quaternion", "nonlinear", "nonlinear-thesis"};

void motionTable(std::ostream& out, const std::vector<HandEyeStudyRow>& rows, HandEyeProtocol p) {
  out << md::row({"figure", "noise", "Tsai–Lenz", "quaternion", "nonlinear (λ = 1/σ̂²)",
                  "nonlinear (thesis λ1 = λ2 = 1, mm)"})
      << md::rule(6);
  const std::pair<const char*, const char*> figures[] = {{"2.8", "uniform, axes"},
                                                         {"2.9", "uniform, axes + translations"},
                                                         {"2.10", "Gaussian, axes"},
                                                         {"2.11", "Gaussian, axes + translations"}};
  for (const auto& [figure, what] : figures)
    for (double level : {1.0, 3.0, 6.0}) {
      if (find(rows, p, figure, level, 2, "nonlinear") == nullptr) continue;
      std::vector<std::string> cells = {std::string(figure) + " (n = 2)",
                                        std::string(what) + " " + md::fixed(level, 0) + " %"};
      for (const char* m : kMotionMethods)
        cells.push_back(cell(find(rows, p, figure, level, 2, m)));
      out << md::row(cells);
    }
  for (int n : {2, 3, 4, 6, 9}) {
    if (find(rows, p, "2.12", 6.0, n, "nonlinear") == nullptr) continue;
    std::vector<std::string> cells = {
        "2.12", "Gaussian 6 % axes, 2 % translations, n = " + std::to_string(n)};
    for (const char* m : kMotionMethods) cells.push_back(cell(find(rows, p, "2.12", 6.0, n, m)));
    out << md::row(cells);
  }
}

// Fig. 2.8–2.11 (n = 2): the nonlinear method against the two-step ones.
void stabilityClaims(const std::vector<HandEyeStudyRow>& rows, HandEyeProtocol p,
                     std::vector<ThesisClaim>& out) {
  int cases = 0, nonlinearBest = 0, tsaiEqualsQuat = 0, gains = 0;
  double gainRotationOnly = 0.0, gainBoth = 0.0;
  for (const char* figure : {"2.8", "2.9", "2.10", "2.11"})
    for (int k = 1; k <= 12; ++k) {
      const double level = 0.5 * k;
      const auto* ts = find(rows, p, figure, level, 2, "tsai-lenz");
      const auto* qu = find(rows, p, figure, level, 2, "quaternion");
      const auto* nl = find(rows, p, figure, level, 2, "nonlinear");
      if (ts == nullptr || qu == nullptr || nl == nullptr) continue;
      ++cases;
      const TwoStep two = twoStep(ts, qu);
      nonlinearBest += nl->eRot <= two.eRot && nl->eTrRel <= two.eTr ? 1 : 0;
      tsaiEqualsQuat += std::abs(ts->eTrRel - qu->eTrRel) <= 0.05 * qu->eTrRel &&
                                std::abs(ts->eRot - qu->eRot) <= 0.05 * qu->eRot
                            ? 1
                            : 0;
      // Precise translations: fig. 2.8 against 2.9 and 2.10 against 2.11, level by level.
      const std::string f(figure);
      const std::string noisy = f == "2.8" ? "2.9" : f == "2.10" ? "2.11" : "";
      if (noisy.empty()) continue;
      const auto* ts2 = find(rows, p, noisy, level, 2, "tsai-lenz");
      const auto* qu2 = find(rows, p, noisy, level, 2, "quaternion");
      const auto* nl2 = find(rows, p, noisy, level, 2, "nonlinear");
      if (ts2 == nullptr || qu2 == nullptr || nl2 == nullptr) continue;
      gainRotationOnly += 1.0 - nl->eTrRel / two.eTr;
      gainBoth += 1.0 - nl2->eTrRel / twoStep(ts2, qu2).eTr;
      ++gains;
    }
  if (cases == 0) return;
  const std::string of = std::to_string(cases);
  out.push_back(thesisClaim("2.8-2.11/nonlinear-most-stable", "Fig. 2.8–2.11",
                            "the nonlinear method is the most stable in every case",
                            "lower e_rot and e_tr than both two-step methods in " +
                                std::to_string(nonlinearBest) + "/" + of + " configurations",
                            nonlinearBest == cases            ? ClaimVerdict::Reproduced
                            : nonlinearBest * 10 >= cases * 9 ? ClaimVerdict::PartlyReproduced
                                                              : ClaimVerdict::NotReproduced));
  out.push_back(thesisClaim(
      "2.8-2.11/tsai-equals-analytic", "Fig. 2.8–2.11",
      "Tsai–Lenz and the analytic method have almost the same stability",
      "within 5 % of each other in both errors in " + std::to_string(tsaiEqualsQuat) + "/" + of +
          " configurations (the bar: 90 %)",
      tsaiEqualsQuat * 10 >= cases * 9 ? ClaimVerdict::Reproduced : ClaimVerdict::NotReproduced));
  if (gains == 0) return;
  gainRotationOnly /= gains;
  gainBoth /= gains;
  out.push_back(thesisClaim(
      "2.8-2.11/gain-larger-precise-translations", "§2.8",
      "the nonlinear method's advantage is larger when the translations are precise",
      "mean translation gain " + md::percent(gainRotationOnly) +
          " with exact translations (fig. 2.8, 2.10) against " + md::percent(gainBoth) +
          " with noisy ones (fig. 2.9, 2.11)",
      gainRotationOnly > gainBoth ? ClaimVerdict::Reproduced : ClaimVerdict::NotReproduced));
}

// Fig. 2.9b's printed numbers and the thesis' own weights.
void figure29Claims(const std::vector<HandEyeStudyRow>& rows, HandEyeProtocol p,
                    std::vector<ThesisClaim>& out) {
  const auto* ts = find(rows, p, "2.9", 3.0, 2, "tsai-lenz");
  const auto* qu = find(rows, p, "2.9", 3.0, 2, "quaternion");
  const auto* nl = find(rows, p, "2.9", 3.0, 2, "nonlinear");
  const auto* th = find(rows, p, "2.9", 3.0, 2, "nonlinear-thesis");
  if (ts == nullptr || qu == nullptr || nl == nullptr || th == nullptr) return;
  const double two = twoStep(ts, qu).eTr;
  out.push_back(thesisClaim("2.9b/nonlinear-5.8-vs-7.5", "Fig. 2.9b, 3 % uniform",
                            "5.8 % (nonlinear) against 7.5 % (two-step), ratio 0.77",
                            md::percent(nl->eTrRel) + " against " + md::percent(two) + ", ratio " +
                                md::fixed(nl->eTrRel / two, 2),
                            nl->eTrRel >= two                 ? ClaimVerdict::NotReproduced
                            : nl->eTrRel / two <= 0.77 + 0.05 ? ClaimVerdict::Reproduced
                                                              : ClaimVerdict::PartlyReproduced));
  out.push_back(
      thesisClaim("2.9b/thesis-weights", "Fig. 2.9b with eq. 2.43's λ1 = λ2 = 1 (mm)",
                  "the printed estimator is more accurate than the two-step methods",
                  md::percent(th->eTrRel) + " against " + md::percent(two) +
                      " (our inverse-variance weights: " + md::percent(nl->eTrRel) + ")",
                  th->eTrRel < two ? ClaimVerdict::Reproduced : ClaimVerdict::NotReproduced));
}

// Fig. 2.12: n = 2..9.
void figure212Claims(const std::vector<HandEyeStudyRow>& rows, HandEyeProtocol p,
                     std::vector<ThesisClaim>& out) {
  auto at = [&](int n, const char* m) { return find(rows, p, "2.12", 6.0, n, m); };
  for (int n : {2, 4, 9})
    if (at(n, "tsai-lenz") == nullptr || at(n, "quaternion") == nullptr ||
        at(n, "nonlinear") == nullptr)
      return;
  const TwoStep t2 = twoStep(at(2, "tsai-lenz"), at(2, "quaternion"));
  const TwoStep t4 = twoStep(at(4, "tsai-lenz"), at(4, "quaternion"));
  const TwoStep t9 = twoStep(at(9, "tsai-lenz"), at(9, "quaternion"));
  const auto *nl2 = at(2, "nonlinear"), *nl4 = at(4, "nonlinear"), *nl9 = at(9, "nonlinear");
  const double ratio4 = nl4->eTrRel / t4.eTr;
  out.push_back(thesisClaim("2.12/n4-4-vs-6.5", "Fig. 2.12, n = 4",
                            "4 % (nonlinear) against 6.5 % (two-step), ratio 0.62",
                            md::percent(nl4->eTrRel) + " against " + md::percent(t4.eTr) +
                                ", ratio " + md::fixed(ratio4, 2) + "; rotation " +
                                md::fixed(nl4->eRot, 4) + " against " + md::fixed(t4.eRot, 4),
                            ratio4 >= 1.0           ? ClaimVerdict::NotReproduced
                            : ratio4 <= 0.62 + 0.05 ? ClaimVerdict::Reproduced
                                                    : ClaimVerdict::PartlyReproduced));
  const bool falls = nl9->eTrRel < nl2->eTrRel && nl9->eRot < nl2->eRot;
  const bool grows = nl9->eRot / t9.eRot < nl2->eRot / t2.eRot;
  out.push_back(thesisClaim(
      "2.12/errors-fall-gap-grows", "Fig. 2.12",
      "the errors fall with n and the nonlinear method's advantage grows",
      "nonlinear e_tr " + md::percent(nl2->eTrRel) + " (n = 2) → " + md::percent(nl9->eTrRel) +
          " (n = 9); rotation ratio to the best two-step "
          "method " +
          md::fixed(nl2->eRot / t2.eRot, 2) + " → " + md::fixed(nl9->eRot / t9.eRot, 2),
      falls && grows ? ClaimVerdict::Reproduced
      : falls        ? ClaimVerdict::PartlyReproduced
                     : ClaimVerdict::NotReproduced));
}

void absoluteTable(std::ostream& out, const std::vector<HandEyeStudyRow>& rows) {
  std::vector<std::string> methods;
  int poses = 0;
  for (const auto& r : rows)
    if (r.c.protocol == HandEyeProtocol::Absolute) {
      poses = r.c.n;
      if (std::find(methods.begin(), methods.end(), r.method) == methods.end())
        methods.push_back(r.method);
    }
  if (methods.empty()) return;
  std::vector<std::string> header = {"X", "noise"};
  header.insert(header.end(), methods.begin(), methods.end());
  header.push_back("1σ coverage (nonlinear)");
  out << "\nAbsolute protocol, " << poses << " poses, all pairs (e_rot / e_tr):\n\n"
      << md::row(header) << md::rule(header.size());
  for (bool halfTurn : {false, true})
    for (double level : {0.5, 2.0, 6.0}) {
      if (find(rows, HandEyeProtocol::Absolute, "absolute", level, poses, "nonlinear", halfTurn) ==
          nullptr)
        continue;
      std::vector<std::string> cells = {halfTurn ? "π" : "random", md::fixed(level, 1) + " %"};
      for (const auto& m : methods)
        cells.push_back(
            cell(find(rows, HandEyeProtocol::Absolute, "absolute", level, poses, m, halfTurn)));
      const auto* nl =
          find(rows, HandEyeProtocol::Absolute, "absolute", level, poses, "nonlinear", halfTurn);
      cells.push_back(nl->coverage1Sigma >= 0.0 ? md::percent(nl->coverage1Sigma) : "—");
      out << md::row(cells);
    }
}

}  // namespace

std::vector<ThesisClaim> handEyeThesisClaims(const std::vector<HandEyeStudyRow>& rows,
                                             HandEyeProtocol protocol) {
  std::vector<ThesisClaim> claims;
  stabilityClaims(rows, protocol, claims);
  figure29Claims(rows, protocol, claims);
  figure212Claims(rows, protocol, claims);
  return claims;
}

std::string handEyeStudyMarkdown(const std::vector<HandEyeStudyRow>& rows) {
  std::ostringstream out;
  int trials = 0;
  for (const auto& r : rows) trials = std::max(trials, r.solved + r.failures);
  for (HandEyeProtocol p : {HandEyeProtocol::Positions, HandEyeProtocol::Motions}) {
    const bool any = std::any_of(rows.begin(), rows.end(),
                                 [&](const HandEyeStudyRow& r) { return r.c.protocol == p; });
    if (!any) continue;
    out << "\n"
        << (p == HandEyeProtocol::Positions
                ? "Protocol `positions` (the thesis': n + 1 camera positions)"
                : "Protocol `motions` (the project's: motions drawn directly)")
        << ", e_rot / e_tr, " << trials << " configurations per point:\n\n";
    motionTable(out, rows, p);
    out << "\nClaims of §2.8 on this protocol:\n\n" << claimsMarkdown(handEyeThesisClaims(rows, p));
  }
  absoluteTable(out, rows);
  return out.str();
}

}  // namespace hew::study
