#pragma once
// The synthetic reproduction of thesis Tab. 3.1 (notes "Proposed synthetic reproduction"),
// run by `handeye-workbench study selfcalib`: the Tab. 3.1 camera (α_u = −2080, α_v = 1415,
// (260, 222), 512 × 512), the thesis' offline X, the 460-point multi-depth grid about 1 m
// away, Tab. 3.1's initialisation (−1700, 1000, 0, 256, 256; X̃ off by 5° and 2 cm), image
// noise σ, 3..7 positions. Errors of the intrinsics and X against the truth (RMS over the
// trials), straight from eq. 3.6 and after the Euclidean bundle, with (a) an exact projective
// reconstruction N_i = M_i H (isolating eq. 3.6) and (b) one estimated from the noisy images;
// one run beside Tab. 3.1; the two degenerate motion sets, which must be refused.

#include "base/Progress.h"
#include "base/Status.h"

#include <ostream>
#include <string>
#include <vector>

namespace hew::selfcalib {

struct StudyOptions {
  int trials = 5;
  unsigned seed = 1995;
  std::vector<double> noisePx = {0.0, 0.1, 0.2, 0.5};
  int minPositions = 3, maxPositions = 7;

  bool check(std::string* why) const;
};

struct StudyOutputs {
  std::ostream* errors = nullptr;      // errors.csv
  std::ostream* tab31 = nullptr;       // tab31.csv
  std::ostream* degenerate = nullptr;  // degenerate.csv
};

// Ok when both degenerate sets were refused; Degenerate otherwise (the CSVs are complete).
Status runSelfCalibStudy(const StudyOptions& options, const StudyOutputs& out,
                         ProgressSink& progress, const StopToken& stop);

}  // namespace hew::selfcalib
