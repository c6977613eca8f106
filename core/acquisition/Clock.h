#pragma once
// The one clock of core/acquisition: seconds of std::chrono::steady_clock (host monotonic),
// so that frame and robot pose stamps from different sources compare.

namespace hew::acquisition {

double steadyNowS();

}  // namespace hew::acquisition
