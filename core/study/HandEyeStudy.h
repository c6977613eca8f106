#pragma once
// The hand-eye stability study of thesis section 2.8 (fig. 2.8–2.12), as a controller:
// options, check(), run(progress, stop) returning typed rows; the CSV and the markdown
// summary are pure functions of the rows.
//
// Protocols (each case below runs under each selected protocol):
//  positions  the thesis' own (§2.8): X random, n + 1 camera positions A_1 … A_{n+1}, the
//             camera motions A_{i+1} A_i⁻¹ and the gripper motions B = X⁻¹ A_{i+1} A_i⁻¹ X.
//             The thesis does not say how the positions are drawn; ours: orientations
//             uniform on SO(3), the target 0.4–0.8 m in front and ±0.15 m across. With
//             n = 2 the two motion axes must be at least 30° apart (positions redrawn):
//             two nearly parallel axes leave the translation undetermined.
//  motions    the project's earlier protocol, kept under its own name: the n motions drawn
//             directly (axes ≥ 30° apart, angles 30–180°, |t| 0.1–0.3 m).
//  absolute   not in the thesis: n = `poses` absolute samples (camera_from_target and
//             base_from_gripper) perturbed, every method (ours on all pairs, OpenCV's five)
//             on identical data, and the coverage of the nonlinear method's reported 1σ.
// In the first two, the noise moves each motion's unit rotation axis (angle kept) and its
// translation by ‖t_nominal‖ = Σ(‖t_A‖ + ‖t_B‖)/2n times the noise (§2.8, fig. 2.7), and
// four estimators run: Tsai–Lenz, the quaternion method, the nonlinear method with the
// project's weights (λ = 1/σ̂², README "Methods") and with the thesis' λ1 = λ2 = 1 (lengths
// in mm), both started from the quaternion solution. Errors as the thesis defines them:
// e_rot = √(mean ‖R̃ − R‖²_F), e_tr = √(mean ‖t̃ − t‖²)/‖t‖, ‖t_X‖ = 157 mm.

#include "base/Progress.h"
#include "base/Status.h"
#include "study/StudyMarkdown.h"

#include <cstdint>
#include <string>
#include <vector>

namespace hew::study {

enum class HandEyeProtocol { Positions, Motions, Absolute };
const char* handEyeProtocolName(HandEyeProtocol p);  // "positions", "motions", "absolute"

// One configuration of the study: a point of one of the thesis' curves.
struct HandEyeCase {
  std::string figure;  // "2.8" … "2.12"; "absolute" for the absolute protocol
  HandEyeProtocol protocol = HandEyeProtocol::Positions;
  bool gaussian = false;
  bool translationNoise = false;  // noise on the translations too ("rotation+translation")
  bool xHalfTurn = false;         // X rotates by exactly π (absolute protocol)
  double levelPct = 0.0;          // noise on the rotation axes (and translations), %
  double translationLevelPct = 0.0;
  int n = 2;  // motions (positions, motions) or absolute poses (absolute)
};

// One method's errors over the case's trials.
struct HandEyeStudyRow {
  HandEyeCase c;
  std::string method;
  double eRot = 0.0, eTrRel = 0.0;  // NaN when every trial failed
  int solved = 0, failures = 0;
  double coverage1Sigma = -1.0;  // fraction of per-axis errors inside the reported 1σ; −1: none
};

struct HandEyeStudyOptions {
  int trials = 1000;  // random configurations per case (thesis: 1000)
  std::uint32_t seed = 1995;
  int poses = 10;  // absolute protocol
  std::vector<HandEyeProtocol> protocols = {HandEyeProtocol::Positions, HandEyeProtocol::Motions,
                                            HandEyeProtocol::Absolute};
  // Only the cases of these figures ("2.9", "2.12", "absolute"); empty: all.
  std::vector<std::string> figures;
  int threads = 0;  // 0: one per hardware thread
  bool check(std::string* why) const;
};

// The cases `options` selects, in output order. Case k draws from caseGenerator(seed, k'),
// k' its index among all cases, so a subset gives the same numbers as the whole study.
std::vector<HandEyeCase> handEyeStudyCases(const HandEyeStudyOptions& options);

Expected<std::vector<HandEyeStudyRow>> runHandEyeStudy(const HandEyeStudyOptions& options,
                                                       ProgressSink& progress,
                                                       const StopToken& stop);

std::string handEyeStudyCsv(const std::vector<HandEyeStudyRow>& rows);
// The thesis' claims of §2.8 (fig. 2.8–2.12) on one motion-based protocol's rows.
std::vector<ThesisClaim> handEyeThesisClaims(const std::vector<HandEyeStudyRow>& rows,
                                             HandEyeProtocol protocol);
// Tables per protocol (levels 1, 3, 6 % and n = 2, 3, 4, 6, 9) and the thesis' claims with
// a verdict computed from the rows.
std::string handEyeStudyMarkdown(const std::vector<HandEyeStudyRow>& rows);

}  // namespace hew::study
