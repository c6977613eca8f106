#include "study/HandEyeStudy.h"

#include "study/StudyNoise.h"
#include "study/detail/CaseRunner.h"
#include "study/detail/HandEyeTrials.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

namespace hew::study {

const char* handEyeProtocolName(HandEyeProtocol p) {
  switch (p) {
    case HandEyeProtocol::Positions:
      return "positions";
    case HandEyeProtocol::Motions:
      return "motions";
    case HandEyeProtocol::Absolute:
      return "absolute";
  }
  return "?";
}

namespace {

struct IndexedCase {
  HandEyeCase c;
  std::uint32_t index;  // among all cases: the random stream
};

std::vector<IndexedCase> allCases(const HandEyeStudyOptions& o) {
  std::vector<IndexedCase> all;
  std::uint32_t index = 0;
  auto add = [&](const HandEyeCase& c) { all.push_back({c, index++}); };
  for (HandEyeProtocol p : {HandEyeProtocol::Positions, HandEyeProtocol::Motions}) {
    // Fig. 2.8–2.11: n = 2, uniform / Gaussian noise on the axes only / on both parts.
    const char* figures[2][2] = {{"2.8", "2.9"}, {"2.10", "2.11"}};
    for (bool gaussian : {false, true})
      for (bool both : {false, true})
        for (int k = 1; k <= 12; ++k)
          add({figures[gaussian ? 1 : 0][both ? 1 : 0], p, gaussian, both, false, 0.5 * k, 0.5 * k,
               2});
    // Fig. 2.12: n = 2..9, Gaussian 6 % on the axes, 2 % on the translations.
    for (int n = 2; n <= 9; ++n) add({"2.12", p, true, true, false, 6.0, 2.0, n});
  }
  for (int k = 1; k <= 12; ++k)
    add({"absolute", HandEyeProtocol::Absolute, true, true, false, 0.5 * k, 0.5 * k, o.poses});
  for (double level : {0.5, 2.0, 6.0})
    add({"absolute", HandEyeProtocol::Absolute, true, true, true, level, level, o.poses});
  return all;
}

std::vector<IndexedCase> selectedCases(const HandEyeStudyOptions& o) {
  std::vector<IndexedCase> out;
  for (const auto& ic : allCases(o)) {
    const bool protocol =
        std::find(o.protocols.begin(), o.protocols.end(), ic.c.protocol) != o.protocols.end();
    const bool figure = o.figures.empty() || std::find(o.figures.begin(), o.figures.end(),
                                                       ic.c.figure) != o.figures.end();
    if (protocol && figure) out.push_back(ic);
  }
  return out;
}

}  // namespace

bool HandEyeStudyOptions::check(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why != nullptr) *why = m;
    return false;
  };
  if (trials < 1 || trials > 1000000)
    return fail("trials must be from 1 to 1000000, not " + std::to_string(trials));
  if (poses < 3 || poses > 200)
    return fail("poses must be from 3 to 200, not " + std::to_string(poses));
  if (protocols.empty()) return fail("no protocol selected");
  if (threads < 0) return fail("threads must be ≥ 0");
  std::vector<HandEyeCase> all;
  for (const auto& ic : allCases(*this)) all.push_back(ic.c);
  for (const auto& f : figures)
    if (!detail::hasFigure(all, f))
      return fail("unknown figure '" + f + "' (" + detail::figureNames(all) + ")");
  return true;
}

std::vector<HandEyeCase> handEyeStudyCases(const HandEyeStudyOptions& options) {
  std::vector<HandEyeCase> out;
  for (const auto& ic : selectedCases(options)) out.push_back(ic.c);
  return out;
}

Expected<std::vector<HandEyeStudyRow>> runHandEyeStudy(const HandEyeStudyOptions& options,
                                                       ProgressSink& progress,
                                                       const StopToken& stop) {
  std::string why;
  if (!options.check(&why)) return Status::invalidInput("study handeye: " + why);
  const auto cases = selectedCases(options);
  if (cases.empty()) return Status::invalidInput("study handeye: the selection has no case");
  std::vector<std::vector<detail::MethodAccumulator>> results(cases.size());
  const Status st = detail::runCases(
      cases.size(), options.threads, "study handeye", progress, stop, [&](size_t k) {
        std::mt19937 rng = caseGenerator(options.seed, cases[k].index);
        return detail::runHandEyeCase(cases[k].c, options.trials, rng, stop, &results[k]);
      });
  if (!st.isOk()) return st;
  std::vector<HandEyeStudyRow> rows;
  for (size_t k = 0; k < cases.size(); ++k)
    for (const auto& a : results[k]) {
      HandEyeStudyRow row;
      row.c = cases[k].c;
      row.method = a.method;
      const double nan = std::numeric_limits<double>::quiet_NaN();
      row.eRot = a.count > 0 ? std::sqrt(a.sumRot2 / a.count) : nan;
      row.eTrRel = a.count > 0 ? std::sqrt(a.sumTr2 / a.count) / 0.157 : nan;
      row.solved = a.count;
      row.failures = a.failures;
      if (a.coverageTotal > 0)
        row.coverage1Sigma = static_cast<double>(a.coverageHits) / a.coverageTotal;
      rows.push_back(row);
    }
  return rows;
}

std::string handEyeStudyCsv(const std::vector<HandEyeStudyRow>& rows) {
  std::ostringstream csv;
  csv << std::setprecision(6);
  csv << "figure,protocol,noise,parts,x_rotation,level_pct,translation_level_pct,n,method,e_rot,"
         "e_tr_rel,solved,failures,coverage_1sigma\n";
  for (const auto& r : rows) {
    csv << r.c.figure << ',' << handEyeProtocolName(r.c.protocol) << ','
        << (r.c.gaussian ? "gaussian" : "uniform") << ','
        << (r.c.translationNoise ? "rotation+translation" : "rotation") << ','
        << (r.c.xHalfTurn ? "pi" : "random") << ',' << r.c.levelPct << ','
        << (r.c.translationNoise ? r.c.translationLevelPct : 0.0) << ',' << r.c.n << ',' << r.method
        << ',';
    if (r.solved > 0)
      csv << r.eRot << ',' << r.eTrRel;
    else
      csv << ',';
    csv << ',' << r.solved << ',' << r.failures << ',';
    if (r.coverage1Sigma >= 0.0) csv << r.coverage1Sigma;
    csv << '\n';
  }
  return csv.str();
}

}  // namespace hew::study
