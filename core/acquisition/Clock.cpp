#include "acquisition/Clock.h"

#include <chrono>

namespace hew::acquisition {

double steadyNowS() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace hew::acquisition
