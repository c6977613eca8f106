// The Markdown summary of `study servo`: the §5.7 table and the thesis' claims, each marked
// reproduced or not with the number that decides it.
#include "servo/detail/StudyRows.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace hew::servo::detail {
namespace {

std::string f(double v, int precision = 3) {
  std::ostringstream o;
  o << std::setprecision(precision) << v;
  return o.str();
}

const ServoRunSummary* find(const std::vector<ServoRunSummary>& runs, int ex, char c,
                            JacobianMode m) {
  for (const auto& r : runs)
    if (r.experiment == ex && r.errorCase == c && r.jacobian == m) return &r;
  return nullptr;
}

std::string iterations(const ServoRunSummary* r) {
  if (!r) return "–";
  return r->converged ? std::to_string(r->iterations)
                      : "no (" + std::to_string(r->iterations) + ")";
}

const char* verdict(bool ok) { return ok ? "**reproduced**" : "**not reproduced**"; }

// |iterations(constant) − iterations(variable)|, a large number when one did not converge.
double gap(const std::vector<ServoRunSummary>& runs, int ex, char c) {
  const auto* v = find(runs, ex, c, JacobianMode::Variable);
  const auto* k = find(runs, ex, c, JacobianMode::Constant);
  if (!v || !k) return 0;
  if (!v->converged || !k->converged) return 1e4;
  return std::abs(k->iterations - v->iterations);
}

void experimentTable(std::ostringstream& md, const std::vector<ServoRunSummary>& runs) {
  md << "| exp | case | iterations variable | iterations constant | median ‖e‖ ratio variable | "
        "‖e‖ monotonic variable | max ‖e‖/‖e₀‖ constant | max component overshoot constant |\n"
        "|---|---|---|---|---|---|---|---|\n";
  for (int ex = 1; ex <= 3; ++ex)
    for (char c = 'a'; c <= 'f'; ++c) {
      const auto* v = find(runs, ex, c, JacobianMode::Variable);
      const auto* k = find(runs, ex, c, JacobianMode::Constant);
      if (!v || !k) continue;
      md << "| " << ex << " | " << c << " | " << iterations(v) << " | " << iterations(k) << " | "
         << f(v->medianDecay, 4) << " | " << (v->monotonic ? "yes" : "no") << " | "
         << f(k->maxErrorPx / std::max(k->initialErrorPx, 1e-12)) << " | "
         << f(k->maxComponentOvershoot) << " |\n";
    }
}

void claims1and2(std::ostringstream& md, const ServoStudyOptions& o,
                 const std::vector<ServoRunSummary>& runs) {
  const double ideal = 1 - o.servo.gain * o.servo.periodS;
  bool varOk = true;
  std::string decays;
  for (int ex = 1; ex <= 3; ++ex) {
    const auto* v = find(runs, ex, 'a', JacobianMode::Variable);
    const bool ok = v && v->converged && v->monotonic && std::abs(v->medianDecay - ideal) < 0.01;
    varOk = varOk && ok;
    decays += (ex > 1 ? ", " : "") + std::string("exp ") + std::to_string(ex) + ": " +
              (v ? f(v->medianDecay, 4) + (v->monotonic ? " monotonic" : " NOT monotonic") : "–");
  }
  const auto* k1 = find(runs, 1, 'a', JacobianMode::Constant);
  const auto* k2 = find(runs, 2, 'a', JacobianMode::Constant);
  const bool degrades = k1 && k2 &&
                        (!k2->converged || k2->iterations > k1->iterations ||
                         k2->maxComponentOvershoot > k1->maxComponentOvershoot);
  md << "1. *Variable J: exponential convergence even for large offsets; constant J: the transient "
        "degrades as the offset grows.* "
     << verdict(varOk && degrades)
     << ". Variable J, ideal case, median per-step ratio ‖e_{k+1}‖/‖e_k‖ (1 − g t_e = " << f(ideal)
     << "): " << decays << ". Constant J, ideal case: exp 1 " << iterations(k1)
     << " iterations, max component overshoot " << (k1 ? f(k1->maxComponentOvershoot) : "–")
     << "; exp 2 " << iterations(k2) << " iterations, overshoot "
     << (k2 ? f(k2->maxComponentOvershoot) : "–") << ".\n";
  bool sens = true;
  std::string gaps;
  for (int ex = 1; ex <= 2; ++ex) {
    const double geo = std::max(gap(runs, ex, 'c'), gap(runs, ex, 'e'));
    const double other = std::max(gap(runs, ex, 'b'), gap(runs, ex, 'd'));
    sens = sens && geo > other;
    gaps += std::string(ex > 1 ? "; " : "") + "exp " + std::to_string(ex) + ": b " +
            f(gap(runs, ex, 'b')) + ", c " + f(gap(runs, ex, 'c')) + ", d " +
            f(gap(runs, ex, 'd')) + ", e " + f(gap(runs, ex, 'e'));
  }
  md << "2. *The difference between the two controllers is most sensitive to the geometric "
        "parameters "
        "(c: gripper points, e: gripper–camera pose).* "
     << verdict(sens)
     << ". |iterations constant − iterations variable| per case (10000 = one did not converge): "
     << gaps << ".\n";
}

void claims3and4(std::ostringstream& md, const std::vector<ServoRunSummary>& runs,
                 const std::vector<JacobianError>& jerr) {
  const auto* v = find(runs, 3, 'a', JacobianMode::Variable);
  const auto* k = find(runs, 3, 'a', JacobianMode::Constant);
  const bool dec = v && k && v->onAxisMaxPx < 1e-6 && k->onAxisMaxPx > 1e-6;
  const bool qualitative = v && k && v->onAxisMaxPx < 0.5 && k->onAxisMaxPx > 100 * v->onAxisMaxPx;
  md << "3. *Decoupling (exp 3): with the variable J the on-axis point's image stays at its goal "
        "(components "
        "1–2 of s* − s stay 0); with the constant J it does not.* Strictly (< 1e-6 px) "
     << verdict(dec) << "; within the 0.5 px stop tolerance and 100× below the constant J "
     << verdict(qualitative) << ". max_k ‖(e₁, e₂)‖: variable " << (v ? f(v->onAxisMaxPx) : "–")
     << " px, constant " << (k ? f(k->onAxisMaxPx) : "–") << " px.\n";
  std::vector<JacobianError> byOffset = jerr;
  std::sort(byOffset.begin(), byOffset.end(), [](const auto& a, const auto& b) {
    return a.offsetDeg + a.offsetCm < b.offsetDeg + b.offsetCm;
  });
  bool grows = true;
  std::string nums;
  for (size_t i = 0; i < byOffset.size(); ++i) {
    if (i > 0 && byOffset[i].relativeError <= byOffset[i - 1].relativeError) grows = false;
    nums += std::string(i ? "; " : "") + "exp " + std::to_string(byOffset[i].experiment) + " (" +
            f(byOffset[i].offsetDeg) + "°, " + f(byOffset[i].offsetCm) +
            " cm): " + f(byOffset[i].relativeError) + ", min eig sym(Ĵ⁺J) " +
            f(byOffset[i].minEigen);
  }
  md << "4. *A constant J amounts to an error in the extrinsics that grows with the initial "
        "offset.* "
     << verdict(grows) << ". ‖Ĵ_goal − J_start‖_F/‖J_start‖_F by growing offset: " << nums << ".\n";
}

void sweeps(std::ostringstream& md, const std::vector<SweepRow>& depth,
            const std::vector<SweepRow>& rotation) {
  md << "\n### §5.8 iterations to ‖s* − s‖ < 0.5 px\n\n| ε (cm) | variable | constant "
        "|\n|---|---|---|\n";
  int faster = 0, closer = 0;
  for (const auto& r : depth) {
    md << "| " << r.x << " | " << iterations(&r.run[0]) << " | " << iterations(&r.run[1]) << " |\n";
    if (r.x > 0) {
      ++closer;
      if (r.run[0].converged && (!r.run[1].converged || r.run[0].iterations < r.run[1].iterations))
        ++faster;
    }
  }
  md << "\n| β (deg) | variable | constant |\n|---|---|---|\n";
  for (const auto& r : rotation)
    md << "| " << r.x << " | " << iterations(&r.run[0]) << " | " << iterations(&r.run[1]) << " |\n";
  md << "\n§5.8 claim, *a goal nearer than the start (ε > 0): the variable J converges faster (the "
        "depths act as an "
        "adaptive gain).* "
     << verdict(closer > 0 && faster == closer) << ": faster at " << faster << " of " << closer
     << " offsets ε > 0.\n";
}

}  // namespace

std::string summaryMarkdown(const ServoStudyOptions& o, const std::vector<ServoRunSummary>& runs,
                            const std::vector<JacobianError>& jerr,
                            const std::vector<SweepRow>& depth,
                            const std::vector<SweepRow>& rotation) {
  std::ostringstream md;
  md << "### §5.7 experiments: iterations to ‖s* − s‖ < " << o.servo.tolerancePx
     << " px (g = " << o.servo.gain << ", t_e = " << o.servo.periodS << " s)\n\n";
  experimentTable(md, runs);
  md << "\n### Claims of §5.7\n\n";
  claims1and2(md, o, runs);
  claims3and4(md, runs, jerr);
  sweeps(md, depth, rotation);
  return md.str();
}

}  // namespace hew::servo::detail
