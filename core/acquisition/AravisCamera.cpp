#include "acquisition/AravisCamera.h"

#include "acquisition/Clock.h"

#include <opencv2/imgproc.hpp>

#include <arv.h>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <mutex>

namespace hew::acquisition {

namespace {

// Aravis' device list and interface switches are process-wide state.
std::mutex& systemMutex() {
  static std::mutex m;
  return m;
}

// Takes the message out of a GError (and frees it); "" when there was none.
std::string takeError(GError*& e) {
  if (!e) return {};
  std::string m = e->message ? e->message : "unknown Aravis error";
  g_clear_error(&e);
  return m;
}

const char* bufferStatusName(ArvBufferStatus s) {
  switch (s) {
    case ARV_BUFFER_STATUS_SUCCESS:
      return "success";
    case ARV_BUFFER_STATUS_CLEARED:
      return "cleared";
    case ARV_BUFFER_STATUS_TIMEOUT:
      return "timeout (packets missing at the end)";
    case ARV_BUFFER_STATUS_MISSING_PACKETS:
      return "missing packets";
    case ARV_BUFFER_STATUS_WRONG_PACKET_ID:
      return "wrong packet id";
    case ARV_BUFFER_STATUS_SIZE_MISMATCH:
      return "size mismatch (payload larger than the buffer)";
    case ARV_BUFFER_STATUS_FILLING:
      return "still filling";
    case ARV_BUFFER_STATUS_ABORTED:
      return "aborted";
    default:
      return "unknown";
  }
}

// Converts one buffer to CV_8UC1 or CV_8UC3 BGR. GenICam names Bayer patterns by the first
// row (BayerRG: R G / G B); OpenCV names them by the second row and column, hence RG -> BG.
Expected<cv::Mat> toMat(ArvBuffer* b) {
  const int w = arv_buffer_get_image_width(b), h = arv_buffer_get_image_height(b);
  size_t size = 0;
  const auto* data = static_cast<const unsigned char*>(arv_buffer_get_image_data(b, &size));
  if (!data || w <= 0 || h <= 0)
    return Status::ioError("the camera sent a buffer without an image");
  gint xPad = 0, yPad = 0;
  arv_buffer_get_image_padding(b, &xPad, &yPad);
  const ArvPixelFormat pf = arv_buffer_get_image_pixel_format(b);
  const int bits = static_cast<int>(ARV_PIXEL_FORMAT_BIT_PER_PIXEL(pf));
  const size_t stride = static_cast<size_t>(w) * static_cast<size_t>(bits / 8) +
                        static_cast<size_t>(std::max(0, xPad));
  if (bits % 8 != 0 || size < stride * static_cast<size_t>(h))
    return Status::invalidInput("the camera's pixel format 0x" +
                                [&] {
                                  char s[16];
                                  std::snprintf(s, sizeof s, "%08x", static_cast<unsigned>(pf));
                                  return std::string(s);
                                }() +
                                " is packed or the buffer is short: choose Mono8, Mono16, RGB8, "
                                "BGR8, Bayer*8 or YUV422 (pixel format setting)");
  void* p = const_cast<unsigned char*>(data);
  cv::Mat out;
  auto bayer = [&](int code) { cv::cvtColor(cv::Mat(h, w, CV_8UC1, p, stride), out, code); };
  switch (pf) {
    case ARV_PIXEL_FORMAT_MONO_8:
      out = cv::Mat(h, w, CV_8UC1, p, stride).clone();
      break;
    case ARV_PIXEL_FORMAT_MONO_10:
    case ARV_PIXEL_FORMAT_MONO_12:
    case ARV_PIXEL_FORMAT_MONO_14:
    case ARV_PIXEL_FORMAT_MONO_16: {
      const int significant = pf == ARV_PIXEL_FORMAT_MONO_10   ? 10
                              : pf == ARV_PIXEL_FORMAT_MONO_12 ? 12
                              : pf == ARV_PIXEL_FORMAT_MONO_14 ? 14
                                                               : 16;
      cv::Mat(h, w, CV_16UC1, p, stride).convertTo(out, CV_8U, 1.0 / (1 << (significant - 8)));
      break;
    }
    case ARV_PIXEL_FORMAT_RGB_8_PACKED:
      cv::cvtColor(cv::Mat(h, w, CV_8UC3, p, stride), out, cv::COLOR_RGB2BGR);
      break;
    case ARV_PIXEL_FORMAT_BGR_8_PACKED:
      out = cv::Mat(h, w, CV_8UC3, p, stride).clone();
      break;
    case ARV_PIXEL_FORMAT_BAYER_RG_8:
      bayer(cv::COLOR_BayerBG2BGR);
      break;
    case ARV_PIXEL_FORMAT_BAYER_BG_8:
      bayer(cv::COLOR_BayerRG2BGR);
      break;
    case ARV_PIXEL_FORMAT_BAYER_GR_8:
      bayer(cv::COLOR_BayerGB2BGR);
      break;
    case ARV_PIXEL_FORMAT_BAYER_GB_8:
      bayer(cv::COLOR_BayerGR2BGR);
      break;
    case ARV_PIXEL_FORMAT_YUV_422_PACKED:
      cv::cvtColor(cv::Mat(h, w, CV_8UC2, p, stride), out, cv::COLOR_YUV2BGR_UYVY);
      break;
    case ARV_PIXEL_FORMAT_YUV_422_YUYV_PACKED:
      cv::cvtColor(cv::Mat(h, w, CV_8UC2, p, stride), out, cv::COLOR_YUV2BGR_YUYV);
      break;
    default: {
      char s[16];
      std::snprintf(s, sizeof s, "%08x", static_cast<unsigned>(pf));
      return Status::invalidInput(
          std::string("the camera's pixel format 0x") + s +
          " is not supported: choose Mono8, Mono16, RGB8, BGR8, Bayer*8 or YUV422");
    }
  }
  return out;
}

}  // namespace

struct AravisCamera::Impl {
  std::string id;          // as asked ("" = first)
  std::string resolvedId;  // the device opened
  std::string description;
  ArvCamera* camera = nullptr;
  ArvStream* stream = nullptr;
  gulong lostHandler = 0;
  std::atomic<bool> lost{false};
  std::atomic<bool> streaming{false};  // connected() reads it without waiting for a grab
  mutable std::mutex infoMutex;        // resolvedId and description, for uri()/description()
  uint64_t frames = 0;
  std::atomic<uint64_t> incomplete{0};
  double exposureUs = 0;   // cached for the stamp (exposure start = arrival − exposure)
  CameraSettings applied;  // what configure() set, re-applied on reconnect
  mutable std::mutex mutex;

  static void onControlLost(ArvDevice*, gpointer self) { static_cast<Impl*>(self)->lost = true; }

  std::string name() const { return "GenICam camera '" + resolvedId + "'"; }

  Status openDevice() {
    std::lock_guard<std::mutex> g(systemMutex());
    if (id.rfind("Fake", 0) == 0) arv_enable_interface("Fake");
    std::string want = id;
    if (want.empty()) {
      arv_update_device_list();
      if (arv_get_n_devices() == 0)
        return Status::ioError(
            "no GenICam camera found: check the cable or network and power; `arv-tool-0.8` lists "
            "what "
            "Aravis sees (GigE Vision cameras must be on the same subnet)");
      want = arv_get_device_id(0);
    }
    GError* e = nullptr;
    camera = arv_camera_new(want.c_str(), &e);
    if (!camera) {
      const std::string m = takeError(e);
      return Status::ioError("cannot open GenICam camera '" + want +
                             "': " + (m.empty() ? "not found" : m) +
                             ". `arv-tool-0.8` lists the IDs Aravis sees; use aravis:ID");
    }
    {
      std::lock_guard<std::mutex> info(infoMutex);
      resolvedId = want;
    }
    const char* vendor = arv_camera_get_vendor_name(camera, &e);
    takeError(e);
    const char* model = arv_camera_get_model_name(camera, &e);
    takeError(e);
    const char* serial = arv_camera_get_device_serial_number(camera, &e);
    takeError(e);
    {
      std::lock_guard<std::mutex> info(infoMutex);
      description = std::string(vendor ? vendor : "?") + " " + (model ? model : "?") + " (serial " +
                    (serial ? serial : "?") + ", " +
                    (arv_camera_is_gv_device(camera)   ? "GigE Vision"
                     : arv_camera_is_uv_device(camera) ? "USB3 Vision"
                                                       : "Aravis") +
                    ")";
    }
    lost = false;
    lostHandler = g_signal_connect(arv_camera_get_device(camera), "control-lost",
                                   G_CALLBACK(&Impl::onControlLost), this);
    if (arv_camera_is_gv_device(camera)) {
      arv_camera_gv_auto_packet_size(camera,
                                     &e);  // best effort: jumbo frames where the link allows
      takeError(e);
    }
    return Status::ok();
  }

  Status startStream() {
    GError* e = nullptr;
    arv_camera_set_acquisition_mode(camera, ARV_ACQUISITION_MODE_CONTINUOUS, &e);
    takeError(e);  // some cameras only have continuous mode
    const guint payload = arv_camera_get_payload(camera, &e);
    if (std::string m = takeError(e); !m.empty())
      return Status::ioError(name() + ": cannot read the payload size: " + m);
    stream = arv_camera_create_stream(camera, nullptr, nullptr, &e);
    if (!stream) return Status::ioError(name() + ": cannot create the stream: " + takeError(e));
    for (int i = 0; i < 8; ++i) arv_stream_push_buffer(stream, arv_buffer_new(payload, nullptr));
    exposureUs = arv_camera_is_exposure_time_available(camera, nullptr)
                     ? arv_camera_get_exposure_time(camera, &e)
                     : 0.0;
    takeError(e);
    arv_camera_start_acquisition(camera, &e);
    if (std::string m = takeError(e); !m.empty()) {
      g_clear_object(&stream);
      return Status::ioError(name() + ": cannot start the acquisition: " + m);
    }
    streaming = true;
    return Status::ok();
  }

  void stopStream() {
    streaming = false;
    if (camera && stream) {
      GError* e = nullptr;
      arv_camera_stop_acquisition(camera, &e);
      takeError(e);
    }
    g_clear_object(&stream);
  }

  void close() {
    stopStream();
    if (camera) {
      if (lostHandler) g_signal_handler_disconnect(arv_camera_get_device(camera), lostHandler);
      lostHandler = 0;
      g_clear_object(&camera);
    }
  }

  // Validates every field first so that a refused setting changes nothing.
  Status validate(const CameraSettings& s) const {
    std::string why;
    if (!s.check(&why)) return Status::invalidInput(why);
    GError* e = nullptr;
    char b[256];
    if (s.exposureUs) {
      if (!arv_camera_is_exposure_time_available(camera, &e))
        return Status::invalidInput(name() + " has no exposure time setting (ExposureTime)");
      double lo = 0, hi = 0;
      arv_camera_get_exposure_time_bounds(camera, &lo, &hi, &e);
      takeError(e);
      if (*s.exposureUs < lo || *s.exposureUs > hi) {
        std::snprintf(b, sizeof b, "exposure %.0f us is outside the camera's range [%.0f, %.0f] us",
                      *s.exposureUs, lo, hi);
        return Status::invalidInput(b);
      }
    }
    if (s.gain) {
      if (!arv_camera_is_gain_available(camera, &e))
        return Status::invalidInput(name() + " has no gain setting (Gain)");
      double lo = 0, hi = 0;
      arv_camera_get_gain_bounds(camera, &lo, &hi, &e);
      takeError(e);
      if (*s.gain < lo || *s.gain > hi) {
        std::snprintf(b, sizeof b, "gain %.2f is outside the camera's range [%.2f, %.2f]", *s.gain,
                      lo, hi);
        return Status::invalidInput(b);
      }
    }
    if (!s.pixelFormat.empty()) {
      guint n = 0;
      const char** names = arv_camera_dup_available_pixel_formats_as_strings(camera, &n, &e);
      takeError(e);
      bool found = false;
      std::string all;
      for (guint i = 0; names && i < n; ++i) {
        if (names[i] && s.pixelFormat == names[i]) found = true;
        if (names[i]) all += (all.empty() ? "" : ", ") + std::string(names[i]);
      }
      g_free(names);
      if (!found)
        return Status::invalidInput("pixel format '" + s.pixelFormat + "' is not offered by " +
                                    name() + " (it offers: " + all + ")");
    }
    if (s.region) {
      gint sw = 0, sh = 0;
      arv_camera_get_sensor_size(camera, &sw, &sh, &e);
      takeError(e);
      const cv::Rect& r = *s.region;
      if (r.x < 0 || r.y < 0 || r.width <= 0 || r.height <= 0 || r.x + r.width > sw ||
          r.y + r.height > sh) {
        std::snprintf(b, sizeof b, "region %dx%d at (%d, %d) does not fit the %dx%d sensor",
                      r.width, r.height, r.x, r.y, sw, sh);
        return Status::invalidInput(b);
      }
    }
    return Status::ok();
  }

  Status apply(const CameraSettings& s) {
    if (Status st = validate(s); !st) return st;
    GError* e = nullptr;
    const bool restart = !s.pixelFormat.empty() || s.region.has_value();
    if (restart) stopStream();
    auto failed = [&](const std::string& what) -> Status {
      const std::string m = takeError(e);
      if (m.empty()) return Status::ok();
      return Status::ioError(name() + ": setting the " + what + " failed: " + m);
    };
    Status st;
    if (s.exposureUs) {
      if (arv_camera_is_exposure_auto_available(camera, nullptr))
        arv_camera_set_exposure_time_auto(camera, ARV_AUTO_OFF, &e);
      takeError(e);
      arv_camera_set_exposure_time(camera, *s.exposureUs, &e);
      if (st = failed("exposure time"); !st) return st;
    }
    if (s.gain) {
      if (arv_camera_is_gain_auto_available(camera, nullptr))
        arv_camera_set_gain_auto(camera, ARV_AUTO_OFF, &e);
      takeError(e);
      arv_camera_set_gain(camera, *s.gain, &e);
      if (st = failed("gain"); !st) return st;
    }
    if (!s.pixelFormat.empty()) {
      arv_camera_set_pixel_format_from_string(camera, s.pixelFormat.c_str(), &e);
      if (st = failed("pixel format"); !st) return st;
    }
    if (s.region) {
      arv_camera_set_region(camera, s.region->x, s.region->y, s.region->width, s.region->height,
                            &e);
      if (st = failed("region"); !st) return st;
    }
    if (restart) return startStream();
    if (s.exposureUs) exposureUs = *s.exposureUs;
    return Status::ok();
  }
};

AravisCamera::AravisCamera() : impl_(std::make_unique<Impl>()) {}

AravisCamera::~AravisCamera() {
  std::lock_guard<std::mutex> g(impl_->mutex);
  impl_->close();
}

Expected<std::unique_ptr<AravisCamera>> AravisCamera::open(const std::string& id) {
  std::unique_ptr<AravisCamera> c(new AravisCamera());
  c->impl_->id = id;
  if (Status st = c->impl_->openDevice(); !st) return st;
  if (Status st = c->impl_->startStream(); !st) return st;
  return c;
}

std::vector<CameraDevice> AravisCamera::list(bool includeFake) {
  std::lock_guard<std::mutex> g(systemMutex());
  if (includeFake) arv_enable_interface("Fake");
  arv_update_device_list();
  std::vector<CameraDevice> out;
  for (unsigned i = 0; i < arv_get_n_devices(); ++i) {
    const char* protocol = arv_get_device_protocol(i);
    if (!includeFake && protocol && std::string(protocol) == "Fake") continue;
    auto str = [](const char* s) { return std::string(s ? s : "?"); };
    out.push_back({"aravis:" + str(arv_get_device_id(i)),
                   str(arv_get_device_vendor(i)) + " " + str(arv_get_device_model(i)) +
                       " (serial " + str(arv_get_device_serial_nbr(i)) + ", " + str(protocol) +
                       ", " + str(arv_get_device_address(i)) + ")"});
  }
  return out;
}

std::string AravisCamera::uri() const {
  std::lock_guard<std::mutex> g(impl_->infoMutex);
  return "aravis:" + impl_->resolvedId;
}

std::string AravisCamera::description() const {
  std::lock_guard<std::mutex> g(impl_->infoMutex);
  return impl_->description;
}

Status AravisCamera::configure(const CameraSettings& s) {
  std::lock_guard<std::mutex> g(impl_->mutex);
  if (!impl_->camera) return Status::ioError("the camera is not open: reconnect");
  Status st = impl_->apply(s);
  if (st) {
    if (s.exposureUs) impl_->applied.exposureUs = s.exposureUs;
    if (s.gain) impl_->applied.gain = s.gain;
    if (!s.pixelFormat.empty()) impl_->applied.pixelFormat = s.pixelFormat;
    if (s.region) impl_->applied.region = s.region;
  }
  return st;
}

CameraSettings AravisCamera::settings() const {
  std::lock_guard<std::mutex> g(impl_->mutex);
  CameraSettings s;
  ArvCamera* c = impl_->camera;
  if (!c) return s;
  GError* e = nullptr;
  if (arv_camera_is_exposure_time_available(c, nullptr)) {
    const double v = arv_camera_get_exposure_time(c, &e);
    if (takeError(e).empty()) s.exposureUs = v;
  }
  if (arv_camera_is_gain_available(c, nullptr)) {
    const double v = arv_camera_get_gain(c, &e);
    if (takeError(e).empty()) s.gain = v;
  }
  const char* pf = arv_camera_get_pixel_format_as_string(c, &e);
  if (takeError(e).empty() && pf) s.pixelFormat = pf;
  gint x = 0, y = 0, w = 0, h = 0;
  arv_camera_get_region(c, &x, &y, &w, &h, &e);
  if (takeError(e).empty()) s.region = cv::Rect(x, y, w, h);
  return s;
}

Expected<Frame> AravisCamera::grab(double timeoutS) {
  std::lock_guard<std::mutex> g(impl_->mutex);
  Impl& m = *impl_;
  if (!m.camera || !m.stream) return Status::ioError("the camera is not streaming: reconnect");
  const std::string lostMessage =
      m.name() + " is disconnected (control lost: cable, power or network): reconnect";
  if (m.lost) return Status::ioError(lostMessage);
  const double deadline = steadyNowS() + std::max(0.0, timeoutS);
  ArvBufferStatus lastBad = ARV_BUFFER_STATUS_SUCCESS;
  int bad = 0;
  for (;;) {
    const double left = deadline - steadyNowS();
    ArvBuffer* b = left > 0
                       ? arv_stream_timeout_pop_buffer(m.stream, static_cast<guint64>(left * 1e6))
                       : nullptr;
    if (!b) {
      if (m.lost) return Status::ioError(lostMessage);
      char msg[256];
      if (bad > 0)
        std::snprintf(msg, sizeof msg,
                      "; %d incomplete frame(s) (%s): lower the frame rate or the packet size, "
                      "check the link",
                      bad, bufferStatusName(lastBad));
      else
        msg[0] = 0;
      char t[64];
      std::snprintf(t, sizeof t, "%.2f", timeoutS);
      return Status::ioError(m.name() + ": no frame within " + t +
                             " s (is a trigger mode on? is the camera streaming?)" + msg);
    }
    const ArvBufferStatus status = arv_buffer_get_status(b);
    if (status != ARV_BUFFER_STATUS_SUCCESS) {
      ++bad;
      ++m.incomplete;
      lastBad = status;
      arv_stream_push_buffer(m.stream, b);
      continue;
    }
    // The system timestamp is the host's arrival time on the wall clock (Aravis 0.8; some
    // back ends use the monotonic clock): map it by its age on whichever clock it matches.
    const double nowS = steadyNowS();
    const double ts = static_cast<double>(arv_buffer_get_system_timestamp(b)) * 1e-9;
    const double ageReal = static_cast<double>(g_get_real_time()) * 1e-6 - ts;
    const double ageMono = static_cast<double>(g_get_monotonic_time()) * 1e-6 - ts;
    double age = std::abs(ageReal) < std::abs(ageMono) ? ageReal : ageMono;
    if (ts <= 0 || !std::isfinite(age) || age < 0 || age > 60) age = 0;
    Expected<cv::Mat> image = toMat(b);
    Frame f;
    f.index = m.frames++;
    f.stampS = nowS - age - m.exposureUs * 1e-6;
    arv_stream_push_buffer(m.stream, b);
    if (!image) return image.status();
    f.image = std::move(*image);
    return f;
  }
}

bool AravisCamera::connected() const { return impl_->streaming && !impl_->lost; }

Status AravisCamera::reconnect() {
  std::lock_guard<std::mutex> g(impl_->mutex);
  Impl& m = *impl_;
  m.close();
  if (!m.resolvedId.empty() && m.id.empty())
    m.id = m.resolvedId;  // the same device, not whichever is first now
  if (Status st = m.openDevice(); !st) return st;
  if (Status st = m.apply(m.applied); !st) return st;
  if (!m.stream) return m.startStream();
  return Status::ok();
}

std::vector<std::string> AravisCamera::availablePixelFormats() const {
  std::lock_guard<std::mutex> g(impl_->mutex);
  std::vector<std::string> out;
  if (!impl_->camera) return out;
  guint n = 0;
  GError* e = nullptr;
  const char** names = arv_camera_dup_available_pixel_formats_as_strings(impl_->camera, &n, &e);
  takeError(e);
  for (guint i = 0; names && i < n; ++i)
    if (names[i]) out.emplace_back(names[i]);
  g_free(names);
  return out;
}

void AravisCamera::sensorSize(int* width, int* height) const {
  std::lock_guard<std::mutex> g(impl_->mutex);
  gint w = 0, h = 0;
  if (impl_->camera) {
    GError* e = nullptr;
    arv_camera_get_sensor_size(impl_->camera, &w, &h, &e);
    takeError(e);
  }
  if (width) *width = w;
  if (height) *height = h;
}

uint64_t AravisCamera::incompleteFrames() const { return impl_->incomplete; }

}  // namespace hew::acquisition
