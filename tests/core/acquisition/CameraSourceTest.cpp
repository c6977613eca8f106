// URIs, image folders and V4L2 without a device.
#include "acquisition/CameraSource.h"
#include "acquisition/FolderCamera.h"
#include "acquisition/RobotPoseSource.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <fstream>

using namespace hew;
using namespace hew::acquisition;
namespace fs = std::filesystem;

TEST(CameraSource, UnknownAndSimUrisAreExplained) {
  auto bogus = openCamera("usb:42");
  ASSERT_FALSE(bogus.hasValue());
  EXPECT_NE(bogus.status().message().find("aravis:ID"), std::string::npos);
  auto sim = openCamera("sim");
  ASSERT_FALSE(sim.hasValue());
  EXPECT_NE(sim.status().message().find("SimulatedCell"), std::string::npos);
  auto robot = openRobot("serial:/dev/ttyS0", {});
  ASSERT_FALSE(robot.hasValue());
  EXPECT_NE(robot.status().message().find("tcp://HOST:PORT"), std::string::npos);
  auto simRobot = openRobot("sim", {});
  EXPECT_FALSE(simRobot.hasValue());
  auto manual = openRobot("manual", {});
  ASSERT_TRUE(manual.hasValue());
  EXPECT_EQ((*manual)->uri(), "manual");
}

TEST(CameraSource, MissingV4l2DeviceIsAClearError) {
  auto c = openCamera("v4l2:/dev/video97");
  ASSERT_FALSE(c.hasValue());
  EXPECT_EQ(c.status().code(), StatusCode::IoError);
  EXPECT_NE(c.status().message().find("no V4L2 device /dev/video97"), std::string::npos)
      << c.status().message();
  auto notDevice = openCamera("v4l2:/etc/hostname");
  ASSERT_FALSE(notDevice.hasValue());
  EXPECT_NE(notDevice.status().message().find("not a V4L2 device"), std::string::npos)
      << notDevice.status().message();
  auto empty = openCamera("v4l2:");
  EXPECT_FALSE(empty.hasValue());
}

TEST(CameraSource, FolderReplaysInNameOrder) {
  const fs::path dir = fs::temp_directory_path() / "hew_acq_folder";
  fs::remove_all(dir);
  fs::create_directories(dir);
  cv::imwrite((dir / "b.png").string(), cv::Mat(20, 30, CV_8UC1, cv::Scalar(200)));
  cv::imwrite((dir / "a.png").string(), cv::Mat(20, 30, CV_8UC3, cv::Scalar(10, 20, 30)));
  std::ofstream(dir / "notes.txt") << "not an image";
  auto c = openCamera("folder:" + dir.string());
  ASSERT_TRUE(c.hasValue()) << c.status().toString();
  auto f1 = (*c)->grab(1.0);
  auto f2 = (*c)->grab(1.0);
  ASSERT_TRUE(f1.hasValue() && f2.hasValue());
  EXPECT_EQ(f1->image.type(), CV_8UC3);  // a.png first
  EXPECT_EQ(f2->image.type(), CV_8UC1);
  EXPECT_LE(f1->stampS, f2->stampS);
  auto f3 = (*c)->grab(1.0);
  ASSERT_FALSE(f3.hasValue());
  EXPECT_NE(f3.status().message().find("replayed"), std::string::npos);
  ASSERT_TRUE((*c)->reconnect().isOk());
  EXPECT_TRUE((*c)->grab(1.0).hasValue());
  CameraSettings s;
  s.exposureUs = 100;
  EXPECT_FALSE((*c)->configure(s).isOk());
  // grabAfter a stamp in the future runs out of images with the replay's message.
  auto later = (*c)->grabAfter(1e12, 1.0);
  EXPECT_FALSE(later.hasValue());
  fs::create_directories(dir / "empty");
  EXPECT_FALSE(openCamera("folder:" + (dir / "empty").string()).hasValue());
  EXPECT_FALSE(openCamera("folder:" + (dir / "missing").string()).hasValue());
}
