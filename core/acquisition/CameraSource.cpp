#include "acquisition/CameraSource.h"

#include "acquisition/AravisCamera.h"
#include "acquisition/Clock.h"
#include "acquisition/FolderCamera.h"
#include "acquisition/V4l2Camera.h"

#include <cctype>
#include <cmath>
#include <cstdio>

namespace hew::acquisition {

bool CameraSettings::check(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (exposureUs && !(std::isfinite(*exposureUs) && *exposureUs > 0))
    return fail("exposure must be a positive number of microseconds");
  if (gain && !std::isfinite(*gain)) return fail("gain must be a finite number");
  if (region && (region->width <= 0 || region->height <= 0 || region->x < 0 || region->y < 0))
    return fail("region needs a positive width and height and a non-negative offset");
  for (char c : pixelFormat)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_')
      return fail("pixel format '" + pixelFormat + "' is not a GenICam name or a FOURCC");
  return true;
}

CameraSource::~CameraSource() = default;

Expected<Frame> CameraSource::grabAfter(double stampS, double timeoutS) {
  const double deadline = steadyNowS() + timeoutS;
  int dropped = 0;
  for (;;) {
    const double left = deadline - steadyNowS();
    if (left <= 0) {
      char b[160];
      std::snprintf(b, sizeof b,
                    "no frame exposed after the robot pose was read within %.2f s (%d older "
                    "frame(s) dropped)",
                    timeoutS, dropped);
      return Status::ioError(uri() + ": " + b);
    }
    Expected<Frame> f = grab(left);
    if (!f) return f;
    if (f->stampS > stampS) return f;
    ++dropped;
  }
}

std::vector<CameraDevice> listCameras(bool includeFakeAravis) {
  std::vector<CameraDevice> out = AravisCamera::list(includeFakeAravis);
  for (auto& d : V4l2Camera::list()) out.push_back(std::move(d));
  return out;
}

Expected<std::unique_ptr<CameraSource>> openCamera(const std::string& uri) {
  auto rest = [&](const std::string& prefix) { return uri.substr(prefix.size()); };
  auto up = [](auto e) -> Expected<std::unique_ptr<CameraSource>> {
    if (!e) return e.status();
    return std::unique_ptr<CameraSource>(std::move(*e));
  };
  if (uri.rfind("aravis:", 0) == 0) return up(AravisCamera::open(rest("aravis:")));
  if (uri.rfind("v4l2:", 0) == 0) return up(V4l2Camera::open(rest("v4l2:")));
  if (uri.rfind("folder:", 0) == 0) return up(FolderCamera::open(rest("folder:")));
  if (uri == "sim")
    return Status::invalidInput(
        "the 'sim' camera belongs to a simulated cell: create a SimulatedCell and use its "
        "camera()");
  return Status::invalidInput("unknown camera '" + uri +
                              "': use aravis:ID, v4l2:/dev/videoN, folder:DIR or sim");
}

}  // namespace hew::acquisition
