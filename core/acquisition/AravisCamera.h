#pragma once
// GenICam cameras (GigE Vision, USB3 Vision) through Aravis' GLib/GObject C API: a
// continuous stream with a small ring of buffers, frames converted to 8-bit grey or BGR.
// Frame stamps: Aravis' system timestamp (taken by the host when the frame arrives, on the
// wall clock) mapped to the steady clock, minus the exposure time, as the exposure start.
// Disconnects: the device's "control-lost" signal (heartbeat lost, cable pulled) and stream
// timeouts turn connected() false; reconnect() opens the same ID again and re-applies the
// settings. The Aravis headers stay in the .cpp.

#include "acquisition/CameraSource.h"

#include <memory>
#include <string>
#include <vector>

namespace hew::acquisition {

class AravisCamera final : public CameraSource {
 public:
  // `id` as Aravis names the device ("" = the first one found). IDs starting with "Fake"
  // enable Aravis' built-in fake interface first.
  static Expected<std::unique_ptr<AravisCamera>> open(const std::string& id);
  static std::vector<CameraDevice> list(bool includeFake);
  ~AravisCamera() override;

  std::string uri() const override;
  std::string description() const override;
  Status configure(const CameraSettings& s) override;
  CameraSettings settings() const override;
  Expected<Frame> grab(double timeoutS) override;
  bool connected() const override;
  Status reconnect() override;

  std::vector<std::string> availablePixelFormats() const;
  void sensorSize(int* width, int* height) const;
  // Tests and diagnostics: frames dropped because the stream delivered them incomplete.
  uint64_t incompleteFrames() const;

 private:
  AravisCamera();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hew::acquisition
