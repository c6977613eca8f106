// Frames from Aravis' built-in fake camera (arv_enable_interface("Fake")): settings, stamps
// on the steady clock, pixel formats, refused settings, reconnect.
#include "acquisition/AravisCamera.h"
#include "acquisition/Clock.h"

#include <gtest/gtest.h>

#include <csignal>
#include <sys/wait.h>
#include <unistd.h>

using namespace hew;
using namespace hew::acquisition;

namespace {

std::unique_ptr<AravisCamera> openFake() {
  auto c = AravisCamera::open("Fake_1");
  EXPECT_TRUE(c.hasValue()) << c.status().toString();
  return c ? std::move(*c) : nullptr;
}

}  // namespace

TEST(AravisCamera, FakeCameraGivesStampedFrames) {
  auto cam = openFake();
  ASSERT_TRUE(cam);
  EXPECT_EQ(cam->uri(), "aravis:Fake_1");
  EXPECT_NE(cam->description().find("Aravis"), std::string::npos) << cam->description();
  int w = 0, h = 0;
  cam->sensorSize(&w, &h);
  EXPECT_EQ(w, 2048);
  EXPECT_EQ(h, 2048);
  CameraSettings s;
  s.region = cv::Rect(0, 0, 640, 480);
  s.exposureUs = 5000;
  s.pixelFormat = "Mono8";
  ASSERT_TRUE(cam->configure(s).isOk());
  const CameraSettings now = cam->settings();
  ASSERT_TRUE(now.exposureUs && now.region);
  EXPECT_NEAR(*now.exposureUs, 5000, 1);
  EXPECT_EQ(now.region->width, 640);
  EXPECT_EQ(now.region->height, 480);
  EXPECT_EQ(now.pixelFormat, "Mono8");
  double previous = 0;
  for (int i = 0; i < 3; ++i) {
    const double before = steadyNowS();
    auto f = cam->grab(3.0);
    ASSERT_TRUE(f.hasValue()) << f.status().toString();
    EXPECT_EQ(f->image.cols, 640);
    EXPECT_EQ(f->image.rows, 480);
    EXPECT_EQ(f->image.type(), CV_8UC1);
    cv::Scalar mean, sd;
    cv::meanStdDev(f->image, mean, sd);
    EXPECT_GT(sd[0], 1.0);  // the fake camera draws a pattern, not a flat image
    EXPECT_GT(f->stampS, previous);
    EXPECT_LT(f->stampS, steadyNowS());
    EXPECT_GT(f->stampS, before - 1.0);  // mapped from the wall clock to the steady clock
    previous = f->stampS;
  }
  // A frame exposed after a given instant: buffered older frames are dropped.
  const double t = steadyNowS();
  auto after = cam->grabAfter(t, 3.0);
  ASSERT_TRUE(after.hasValue()) << after.status().toString();
  EXPECT_GT(after->stampS, t);
  EXPECT_TRUE(cam->connected());
}

TEST(AravisCamera, ColourFormatsAreConvertedToBgr) {
  auto cam = openFake();
  ASSERT_TRUE(cam);
  const auto formats = cam->availablePixelFormats();
  ASSERT_FALSE(formats.empty());
  for (const std::string pf : {"RGB8", "BayerRG8", "Mono16"}) {
    if (std::find(formats.begin(), formats.end(), pf) == formats.end()) continue;
    CameraSettings s;
    s.pixelFormat = pf;
    s.region = cv::Rect(0, 0, 320, 240);
    ASSERT_TRUE(cam->configure(s).isOk()) << pf;
    auto f = cam->grab(3.0);
    ASSERT_TRUE(f.hasValue()) << pf << ": " << f.status().toString();
    EXPECT_EQ(f->image.cols, 320) << pf;
    EXPECT_EQ(f->image.type(), pf == "Mono16" ? CV_8UC1 : CV_8UC3) << pf;
  }
}

TEST(AravisCamera, RefusedSettingsNameTheProblemAndChangeNothing) {
  auto cam = openFake();
  ASSERT_TRUE(cam);
  const CameraSettings before = cam->settings();
  CameraSettings gain;
  gain.gain = 1000;
  gain.exposureUs = 2000;
  Status st = cam->configure(gain);
  EXPECT_FALSE(st.isOk());
  EXPECT_NE(st.message().find("gain"), std::string::npos) << st.message();
  EXPECT_NEAR(*cam->settings().exposureUs, *before.exposureUs,
              1e-6);  // validated before anything was set
  CameraSettings pf;
  pf.pixelFormat = "Mono99";
  st = cam->configure(pf);
  EXPECT_FALSE(st.isOk());
  EXPECT_NE(st.message().find("Mono8"), std::string::npos) << st.message();  // lists what it offers
  CameraSettings region;
  region.region = cv::Rect(2000, 0, 640, 480);
  st = cam->configure(region);
  EXPECT_FALSE(st.isOk());
  EXPECT_NE(st.message().find("sensor"), std::string::npos) << st.message();
  CameraSettings negative;
  negative.exposureUs = -5;
  EXPECT_FALSE(cam->configure(negative).isOk());
  auto f = cam->grab(3.0);  // still streaming
  EXPECT_TRUE(f.hasValue()) << f.status().toString();
}

TEST(AravisCamera, ReconnectReappliesTheSettings) {
  auto cam = openFake();
  ASSERT_TRUE(cam);
  CameraSettings s;
  s.region = cv::Rect(0, 0, 400, 300);
  ASSERT_TRUE(cam->configure(s).isOk());
  ASSERT_TRUE(cam->reconnect().isOk());
  EXPECT_TRUE(cam->connected());
  auto f = cam->grab(3.0);
  ASSERT_TRUE(f.hasValue()) << f.status().toString();
  EXPECT_EQ(f->image.cols, 400);
  EXPECT_EQ(f->image.rows, 300);
}

TEST(AravisCamera, UnknownDeviceIsAClearError) {
  auto c = AravisCamera::open("No-Such-Camera-42");
  ASSERT_FALSE(c.hasValue());
  EXPECT_NE(c.status().message().find("arv-tool-0.8"), std::string::npos) << c.status().message();
  const auto devices = listCameras(true);
  bool fake = false;
  for (const auto& d : devices) fake = fake || d.uri == "aravis:Fake_1";
  EXPECT_TRUE(fake);
  auto viaUri = openCamera("aravis:Fake_1");
  ASSERT_TRUE(viaUri.hasValue()) << viaUri.status().toString();
  EXPECT_TRUE((*viaUri)->grab(3.0).hasValue());
}

// The fake GigE Vision camera (aravis-tools) on the loopback interface: frames over GVSP,
// then the camera process dies: the control-lost signal turns connected() false with a clear
// Status; once it runs again reconnect() brings the stream back.
namespace {

pid_t startFakeGv() {
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execlp("arv-fake-gv-camera-0.8", "arv-fake-gv-camera-0.8", "-i", "127.0.0.1", "-s", "HEW7",
             static_cast<char*>(nullptr));
    std::_Exit(127);
  }
  return pid;
}

void stopFakeGv(pid_t pid) {
  if (pid <= 0) return;
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
}

std::unique_ptr<AravisCamera> openGv() {
  for (int attempt = 0; attempt < 20; ++attempt) {  // the fake camera needs a moment to listen
    auto c = AravisCamera::open("127.0.0.1");
    if (c) return std::move(*c);
    ::usleep(200000);
  }
  return nullptr;
}

}  // namespace

TEST(AravisCamera, FakeGigEVisionCameraDisconnectAndReconnect) {
  pid_t pid = startFakeGv();
  ASSERT_GT(pid, 0);
  auto cam = openGv();
  ASSERT_TRUE(cam) << "arv-fake-gv-camera-0.8 did not answer on 127.0.0.1";
  EXPECT_NE(cam->description().find("GigE Vision"), std::string::npos) << cam->description();
  CameraSettings s;
  s.region = cv::Rect(0, 0, 320, 240);
  ASSERT_TRUE(cam->configure(s).isOk());
  auto f = cam->grab(5.0);
  ASSERT_TRUE(f.hasValue()) << f.status().toString();
  EXPECT_EQ(f->image.cols, 320);
  stopFakeGv(pid);
  pid = -1;
  const double killedAt = steadyNowS();
  // Frames stop at once; the heartbeat notices the lost control within a few seconds.
  bool lost = false;
  std::string message;
  for (int i = 0; i < 40 && !lost; ++i) {
    auto g = cam->grab(0.25);
    if (!g) message = g.status().message();
    lost = !cam->connected();
  }
  EXPECT_TRUE(lost);
  std::printf("control lost noticed after %.1f s\n", steadyNowS() - killedAt);
  auto after = cam->grab(0.25);
  ASSERT_FALSE(after.hasValue());
  EXPECT_NE(after.status().message().find("disconnected"), std::string::npos)
      << after.status().message();
  // (A reconnect while nobody answers fails after Aravis' 10 s open timeout: not run here.)
  pid = startFakeGv();
  ::usleep(300000);
  const double t = steadyNowS();
  bool back = false;
  for (int attempt = 0; attempt < 20 && !back; ++attempt) {
    back = cam->reconnect().isOk();
    if (!back) ::usleep(200000);
  }
  ASSERT_TRUE(back);
  std::printf("reconnect took %.1f s\n", steadyNowS() - t);
  EXPECT_TRUE(cam->connected());
  auto again = cam->grab(5.0);
  ASSERT_TRUE(again.hasValue()) << again.status().toString();
  EXPECT_EQ(again->image.cols, 320);  // the region was re-applied
  cam.reset();
  stopFakeGv(pid);
}
