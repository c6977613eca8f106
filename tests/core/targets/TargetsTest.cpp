// Layouts against OpenCV's own boards, detection of every target type on warped ideal prints
// (truth from the same homography), the board frame fixed by the layout whatever the detector
// or the view, ChArUco legacy layout and partial views, and batch detection.
#include "targets/TargetDetector.h"
#include "targets/TargetLayout.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <opencv2/aruco/charuco.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <filesystem>
#include <fstream>

using namespace hew;
using namespace hew::targets;

namespace {

struct View {
  cv::Mat image;
  Eigen::Matrix3d imageFromBoard;  // homography on board (x, y)
};

// A view of the print: camera K, board rotated by (roll, pitch, yaw) at distance z, centred.
View renderView(const TargetLayout& layout, double yawDeg, double tiltDeg, double distance,
                cv::Size size = {800, 600}, double blur = 0.6) {
  auto tex = renderTargetTexture(layout, 4000.0);
  EXPECT_TRUE(tex.hasValue());
  Eigen::Matrix3d K;
  K << 700, 0, size.width / 2.0, 0, 700, size.height / 2.0, 0, 0, 1;
  const Eigen::Vector2d centre = 0.5 * (layout.printMin + layout.printMax);
  Eigen::Matrix3d r = (Eigen::AngleAxisd(yawDeg * M_PI / 180, Eigen::Vector3d::UnitZ()) *
                       Eigen::AngleAxisd(tiltDeg * M_PI / 180, Eigen::Vector3d::UnitX()))
                          .toRotationMatrix();
  // Look at the printed face: for frames with z out of the print, turn the board over.
  if (layout.faceNormal.z() > 0)
    r = r * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Vector3d t =
      Eigen::Vector3d(0, 0, distance) - r * Eigen::Vector3d(centre.x(), centre.y(), 0);
  Eigen::Matrix3d rt;
  rt.col(0) = r.col(0);
  rt.col(1) = r.col(1);
  rt.col(2) = t;
  View v;
  v.imageFromBoard = K * rt;
  Eigen::Matrix3d a = Eigen::Matrix3d::Identity();
  a.topRows<2>() = tex->pixelFromBoard;
  // Texture pixel centres sit at integer + 0.5; warpPerspective samples at integers.
  Eigen::Matrix3d shift = Eigen::Matrix3d::Identity();
  shift(0, 2) = shift(1, 2) = -0.5;
  const Eigen::Matrix3d h = v.imageFromBoard * a.inverse() * shift.inverse();
  cv::Mat hm(3, 3, CV_64F);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) hm.at<double>(i, j) = h(i, j);
  cv::Mat texBlur;
  cv::GaussianBlur(tex->image, texBlur, cv::Size(0, 0), 2.0);
  cv::warpPerspective(texBlur, v.image, hm, size, cv::INTER_LINEAR, cv::BORDER_CONSTANT,
                      cv::Scalar(200));
  if (blur > 0) cv::GaussianBlur(v.image, v.image, cv::Size(0, 0), blur);
  return v;
}

double maxError(const TargetDetection& d, const View& v) {
  double e = 0;
  for (size_t k = 0; k < d.size(); ++k) {
    const Eigen::Vector3d p =
        v.imageFromBoard * Eigen::Vector3d(d.objectPoints[k].x(), d.objectPoints[k].y(), 1.0);
    e = std::max(e, (p.head<2>() / p.z() - d.imagePoints[k]).norm());
  }
  return e;
}

TargetSpec chessboard(ChessboardDetector det = ChessboardDetector::Classic) {
  TargetSpec s;
  s.rows = 6;
  s.cols = 9;
  s.squareSize = 0.02;
  s.chessboardDetector = det;
  return s;
}

TargetSpec charuco(int cols, int rows, bool legacy) {
  TargetSpec s;
  s.type = TargetType::Charuco;
  s.cols = cols;
  s.rows = rows;
  s.squareSize = 0.03;
  s.markerSize = 0.022;
  s.dictionary = "DICT_5X5_100";
  s.legacyCharuco = legacy;
  return s;
}

TargetSpec aprilgrid() {
  TargetSpec s;
  s.type = TargetType::AprilGrid;
  s.cols = 5;
  s.rows = 4;
  s.markerSize = 0.03;
  s.spacing = 0.3;
  s.dictionary = "tag36h11";
  return s;
}

TargetDetection detect(const TargetSpec& spec, const cv::Mat& img) {
  auto det = TargetDetector::create(spec);
  EXPECT_TRUE(det.hasValue()) << det.status().toString();
  return (*det)->detect(img);
}

}  // namespace

TEST(TargetLayout, CharucoMatchesOpenCv46AndLegacyMovesMarkers) {
  auto dict = cv::aruco::getPredefinedDictionary(cv::aruco::DICT_5X5_100);
  for (int rows : {5, 6}) {
    auto board = cv::aruco::CharucoBoard::create(7, rows, 0.03f, 0.022f, dict);
    auto l = makeLayout(charuco(7, rows, false));
    ASSERT_TRUE(l.hasValue());
    ASSERT_EQ(l->markers.size(), board->ids.size());
    for (size_t k = 0; k < board->ids.size(); ++k) {
      EXPECT_EQ(l->markers[k].id, board->ids[k]);
      for (int c = 0; c < 4; ++c)
        EXPECT_NEAR((l->markers[k].corners[c] -
                     Eigen::Vector3d(board->objPoints[k][c].x, board->objPoints[k][c].y, 0))
                        .norm(),
                    0, 1e-6);
    }
    ASSERT_EQ(l->points.size(), board->chessboardCorners.size());
    for (size_t k = 0; k < l->points.size(); ++k)
      EXPECT_NEAR((l->points[k] -
                   Eigen::Vector3d(board->chessboardCorners[k].x, board->chessboardCorners[k].y, 0))
                      .norm(),
                  0, 1e-6);
  }
  // Legacy (OpenCV <= 4.5) with an even number of rows: marker 0 in the top-left square.
  auto legacy = makeLayout(charuco(7, 6, true));
  ASSERT_TRUE(legacy.hasValue());
  EXPECT_LT(legacy->markers[0].corners[0].x(), 0.03);
  EXPECT_LT(legacy->markers[0].corners[0].y(), 0.03);
  // ... and with odd rows the legacy layout is the 4.6 one.
  auto odd = makeLayout(charuco(7, 5, true)), odd46 = makeLayout(charuco(7, 5, false));
  EXPECT_EQ((odd->markers[0].corners[0] - odd46->markers[0].corners[0]).norm(), 0.0);
}

TEST(TargetLayout, ArucoGridMatchesOpenCv) {
  auto dict = cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50);
  auto board = cv::aruco::GridBoard::create(4, 3, 0.04f, 0.01f, dict);
  TargetSpec s;
  s.type = TargetType::ArucoGrid;
  s.cols = 4;
  s.rows = 3;
  s.markerSize = 0.04;
  s.spacing = 0.01;
  s.dictionary = "DICT_4X4_50";
  auto l = makeLayout(s);
  ASSERT_TRUE(l.hasValue());
  for (size_t k = 0; k < board->ids.size(); ++k)
    for (int c = 0; c < 4; ++c)
      EXPECT_NEAR((*l->point(4 * board->ids[k] + c) -
                   Eigen::Vector3d(board->objPoints[k][c].x, board->objPoints[k][c].y, 0))
                      .norm(),
                  0, 1e-6);
}

TEST(TargetSpec, RejectsBadDescriptions) {
  std::string why;
  TargetSpec s = chessboard();
  s.squareSize = 0;
  EXPECT_FALSE(s.check(&why));
  EXPECT_NE(why.find("square"), std::string::npos);
  s = chessboard();
  s.rows = s.cols = 7;
  EXPECT_FALSE(s.check(&why));
  TargetSpec c = charuco(5, 5, false);
  c.dictionary = "DICT_9X9";
  EXPECT_FALSE(c.check(&why));
  TargetSpec a = aprilgrid();
  a.dictionary = "tag99h1";
  EXPECT_FALSE(a.check(&why));
  EXPECT_FALSE(TargetDetector::create(a).hasValue());
}

// Every target type, detected on a tilted view, lands on the true projections.
TEST(TargetDetection, EveryTypeOnAWarpedPrint) {
  std::vector<std::pair<TargetSpec, size_t>> cases;
  cases.push_back({chessboard(), 54});
  cases.push_back({chessboard(ChessboardDetector::SectorBased), 54});
  cases.push_back({charuco(7, 5, false), 24});
  cases.push_back({charuco(6, 6, true), 25});
  TargetSpec aruco;
  aruco.type = TargetType::ArucoGrid;
  aruco.cols = 4;
  aruco.rows = 3;
  aruco.markerSize = 0.03;
  aruco.spacing = 0.008;
  aruco.dictionary = "DICT_4X4_50";
  cases.push_back({aruco, 48});
  cases.push_back({aprilgrid(), 80});
  TargetSpec tag;
  tag.type = TargetType::AprilTag;
  tag.rows = tag.cols = 1;
  tag.markerSize = 0.08;
  tag.dictionary = "tag36h11";
  tag.firstId = 3;
  cases.push_back({tag, 4});
  TargetSpec circles;
  circles.type = TargetType::CircleGrid;
  circles.cols = 7;
  circles.rows = 5;
  circles.squareSize = 0.025;
  cases.push_back({circles, 35});
  TargetSpec acircles = circles;
  acircles.type = TargetType::AsymmetricCircleGrid;
  acircles.cols = 4;
  acircles.rows = 7;
  acircles.squareSize = 0.018;
  cases.push_back({acircles, 28});
  for (const auto& [spec, expected] : cases) {
    auto layout = makeLayout(spec);
    ASSERT_TRUE(layout.hasValue()) << spec.describe();
    const View v = renderView(*layout, 8.0, 25.0, spec.type == TargetType::AprilTag ? 0.25 : 0.32);
    const TargetDetection d = detect(spec, v.image);
    ASSERT_TRUE(d.found) << spec.describe() << ": " << d.reason;
    EXPECT_EQ(d.size(), expected) << spec.describe();
    EXPECT_LT(maxError(d, v), 0.35) << spec.describe();
  }
}

// The board frame comes from the print, not from the detector: the board turned by 180° (and
// by 90°) in the image still yields each point id at its own printed corner.
TEST(TargetDetection, ChessboardFrameIndependentOfViewAndDetector) {
  for (auto det : {ChessboardDetector::Classic, ChessboardDetector::SectorBased}) {
    auto layout = makeLayout(chessboard(det));
    for (double yaw : {0.0, 90.0, 180.0, 270.0, 150.0}) {
      const View v = renderView(*layout, yaw, 20.0, 0.35);
      const TargetDetection d = detect(chessboard(det), v.image);
      ASSERT_TRUE(d.found) << yaw << " " << d.reason;
      EXPECT_LT(maxError(d, v), 0.4)
          << "yaw " << yaw << " detector " << chessboardDetectorName(det);
    }
  }
}

TEST(TargetDetection, ChessboardDetectorsAgreeOnTheVispImages) {
  const std::string dir = std::string(HEW_DATASETS_DIR) + "/visp-franka-eye-in-hand/";
  TargetSpec s = chessboard();
  s.squareSize = 0.0236;
  TargetSpec sb = s;
  sb.chessboardDetector = ChessboardDetector::SectorBased;
  int reorderedDiffers = 0;
  for (int i = 1; i <= 8; ++i) {
    cv::Mat img =
        cv::imread(dir + "franka_image-" + std::to_string(i) + ".png", cv::IMREAD_GRAYSCALE);
    ASSERT_FALSE(img.empty());
    const TargetDetection a = detect(s, img), b = detect(sb, img);
    ASSERT_TRUE(a.found && b.found) << i;
    ASSERT_EQ(a.size(), b.size());
    double e = 0;
    for (size_t k = 0; k < a.size(); ++k)
      e = std::max(e, (a.imagePoints[k] - b.imagePoints[k]).norm());
    EXPECT_LT(e, 2.0) << "image "
                      << i;  // SB and cornerSubPix differ by ~0.5 px on these blurred images
    reorderedDiffers += a.reordered != b.reordered;
  }
  // The raw detector orders do differ on these images (the reason for canonicalising).
  EXPECT_GT(reorderedDiffers, 0);
}

TEST(TargetDetection, CharucoPartialViewAndWrongLayout) {
  const TargetSpec spec = charuco(8, 6, false);
  auto layout = makeLayout(spec);
  View v = renderView(*layout, -5.0, 15.0, 0.34);
  // Hide the right third of the board.
  v.image(cv::Rect(v.image.cols * 2 / 3, 0, v.image.cols / 3, v.image.rows)).setTo(200);
  const TargetDetection d = detect(spec, v.image);
  ASSERT_TRUE(d.found) << d.reason;
  EXPECT_GT(d.size(), 10u);
  EXPECT_LT(d.size(), 35u);
  EXPECT_LT(maxError(d, v), 0.35);
  // A legacy print read with the 4.6 layout: the markers sit in the wrong squares, so no
  // corner survives the marker check (instead of corners in wrong places).
  TargetSpec legacy = spec;
  legacy.legacyCharuco = true;
  auto legacyLayout = makeLayout(legacy);
  const View lv = renderView(*legacyLayout, 0.0, 10.0, 0.34);
  const TargetDetection wrong = detect(spec, lv.image);
  if (wrong.found) EXPECT_LT(maxError(wrong, lv), 0.5);
  const TargetDetection right = detect(legacy, lv.image);
  ASSERT_TRUE(right.found) << right.reason;
  EXPECT_EQ(right.size(), 35u);
  EXPECT_LT(maxError(right, lv), 0.35);
}

TEST(TargetDetection, AprilGridPartialViewAndCornerOrder) {
  const TargetSpec spec = aprilgrid();
  auto layout = makeLayout(spec);
  View v = renderView(*layout, 30.0, 20.0, 0.3);
  v.image(cv::Rect(0, 0, v.image.cols / 2, v.image.rows)).setTo(255);
  const TargetDetection d = detect(spec, v.image);
  ASSERT_TRUE(d.found) << d.reason;
  EXPECT_LT(d.size(), 80u);
  EXPECT_LT(maxError(d, v), 0.35);
}

TEST(TargetDetection, BatchMatchesSerialAndReportsMissingFiles) {
  const std::string dir = std::string(HEW_DATASETS_DIR) + "/visp-franka-eye-in-hand/";
  std::vector<std::string> paths;
  for (int i = 1; i <= 8; ++i) paths.push_back(dir + "franka_image-" + std::to_string(i) + ".png");
  paths.push_back(dir + "does-not-exist.png");
  const auto tmp = std::filesystem::temp_directory_path() / "hew_targets_corrupt.png";
  { std::ofstream(tmp) << "not a png"; }
  paths.push_back(tmp.string());
  TargetSpec s = chessboard();
  s.squareSize = 0.0236;
  NullProgress progress;
  auto batch = detectBatch(paths, s, {}, progress, StopToken(), 2);
  ASSERT_TRUE(batch.hasValue());
  ASSERT_EQ(batch->size(), paths.size());
  auto one = TargetDetector::create(s);
  for (int i = 0; i < 8; ++i) {
    const auto d = (*one)->detectFile(paths[i]);
    ASSERT_TRUE((*batch)[i].found);
    EXPECT_EQ((*batch)[i].imagePoints.front(), d.imagePoints.front());
  }
  EXPECT_FALSE((*batch)[8].found);
  EXPECT_NE((*batch)[8].reason.find("not found"), std::string::npos);
  EXPECT_FALSE((*batch)[9].found);
  EXPECT_NE((*batch)[9].reason.find("decode"), std::string::npos);
}
