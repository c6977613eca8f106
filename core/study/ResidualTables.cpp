#include "study/ResidualTables.h"

#include "study/StudyMarkdown.h"

namespace hew::study {

std::string handEyeResidualTable(const handeye::HandEyeReport& report,
                                 const std::string& formulation) {
  const bool projective = formulation == "MY = M'YB";
  std::string out = formulation + ", " + std::to_string(report.diagnostics.motionCount) +
                    " motions (" + report.diagnostics.motionSet + "):\n\n" +
                    md::row({"method", projective ? "Σ‖N R_Y − R_Y R_B‖²" : "Σ‖R_A R_X − R_X R_B‖²",
                             projective ? "Σ‖(N − I)t_Y − R_Y t_B + t_N‖² / Σ‖R_Y t_B − t_N‖²"
                                        : "Σ‖(R_A − I)t_X − R_X t_B + t_A‖² / Σ‖R_X t_B − t_A‖²"}) +
                    md::rule(3);
  for (const auto& r : report.results) {
    if (!r.ok) {
      out += md::row({handeye::methodName(r.method), "failed: " + r.error, ""});
      continue;
    }
    const auto& t = r.motionResiduals.thesis;
    out += md::row({handeye::methodName(r.method), md::fixed(t.rotationSumSq, 6),
                    md::fixed(t.translationRelative, 6)});
  }
  // The thesis' reading of its tables: the nonlinear method gives the smallest translation
  // residual of its three methods (sometimes at the expense of the rotation).
  const handeye::MethodResult* best = nullptr;
  const handeye::MethodResult* nonlinear = nullptr;
  for (const auto& r : report.results) {
    const bool thesisMethod = r.method == handeye::Method::TsaiLenz ||
                              r.method == handeye::Method::Quaternion ||
                              r.method == handeye::Method::Nonlinear;
    if (!r.ok || !thesisMethod) continue;
    if (r.method == handeye::Method::Nonlinear) nonlinear = &r;
    if (best == nullptr || r.motionResiduals.thesis.translationRelative <
                               best->motionResiduals.thesis.translationRelative)
      best = &r;
  }
  if (best != nullptr && nonlinear != nullptr)
    out +=
        "\n- Tab. 2.1–2.3, \"the nonlinear method gives the most precise translation\" (of "
        "tsai-lenz, quaternion, nonlinear): smallest here: " +
        std::string(handeye::methodName(best->method)) + ": **" +
        claimVerdictName(best == nonlinear ? ClaimVerdict::Reproduced
                                           : ClaimVerdict::NotReproduced) +
        "** on these data.\n";
  return out;
}

std::string robotWorldResidualTable(const handeye::RobotWorldReport& report) {
  std::string out = "AX = ZB, " + std::to_string(report.sampleIds.size()) + " samples:\n\n" +
                    md::row({"method", "Σ‖R_A R_X − R_Z R_B‖²",
                             "(Σ‖R_A t_X + t_A − R_Z t_B − t_Z‖² / Σ‖R_A t_X + t_A‖²)^½"}) +
                    md::rule(3);
  for (const auto& r : report.results) {
    if (!r.ok) {
      out += md::row({handeye::robotWorldMethodName(r.method), "failed: " + r.error, ""});
      continue;
    }
    out +=
        md::row({handeye::robotWorldMethodName(r.method), md::fixed(r.axzb.thesis.rotationSumSq, 6),
                 md::fixed(r.axzb.thesis.translationRelative, 6)});
  }
  // Tab. 2.4–2.5's reading: the nonlinear method's translation residual is the smaller (its
  // rotation residual may be the larger: it minimises both together).
  const handeye::RobotWorldResult* linear = nullptr;
  const handeye::RobotWorldResult* nonlinear = nullptr;
  for (const auto& r : report.results) {
    if (!r.ok) continue;
    if (r.method == handeye::RobotWorldMethod::Linear) linear = &r;
    if (r.method == handeye::RobotWorldMethod::Nonlinear) nonlinear = &r;
  }
  if (linear != nullptr && nonlinear != nullptr) {
    const double lin = linear->axzb.thesis.translationRelative;
    const double non = nonlinear->axzb.thesis.translationRelative;
    out +=
        "\n- Tab. 2.4–2.5, \"the nonlinear method's translation residual is smaller than the "
        "linear one's\": " +
        md::fixed(non, 6) + " against " + md::fixed(lin, 6) + ": **" +
        claimVerdictName(non < lin ? ClaimVerdict::Reproduced : ClaimVerdict::NotReproduced) +
        "** on these data.\n";
  }
  return out;
}

}  // namespace hew::study
