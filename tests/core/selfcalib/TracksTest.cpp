#include "selfcalib/Tracks.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <random>

namespace hew::selfcalib {
namespace {

TEST(Tracks, CornerIdsJoinObservationsAndShortTracksAreDropped) {
  targets::TargetDetection a, b, c;
  a.found = b.found = c.found = true;
  a.pointIds = {0, 1, 2};
  a.imagePoints = {{1, 1}, {2, 2}, {3, 3}};
  b.pointIds = {2, 0};
  b.imagePoints = {{13, 13}, {11, 11}};
  c.pointIds = {0, 2};
  c.imagePoints = {{21, 21}, {23, 23}};
  targets::TargetDetection missing;  // found = false: no observations
  const TrackSet t = cornerTracks({a, std::nullopt, b, missing, c}, 3);
  EXPECT_EQ(t.imageCount, 5);
  ASSERT_EQ(t.tracks.size(), 2u);  // point 1 is seen once only
  EXPECT_EQ(t.tracks[0].images, (std::vector<int>{0, 2, 4}));
  EXPECT_EQ(t.tracks[0].pixels[1], Eigen::Vector2d(11, 11));
  EXPECT_EQ(t.tracks[1].pixels[2], Eigen::Vector2d(23, 23));
}

TEST(Tracks, FeatureTracksFollowAKnownShift) {
  // A random texture and two shifted copies: every verified track moves by the shift.
  std::mt19937 rng(3);
  cv::Mat noise(240, 320, CV_8U);
  cv::randu(noise, 0, 255);
  cv::Mat base;
  cv::GaussianBlur(noise, base, cv::Size(0, 0), 2.0);
  cv::normalize(base, base, 0, 255, cv::NORM_MINMAX);
  std::vector<cv::Mat> images;
  for (double dx : {0.0, 7.0, 15.0}) {
    cv::Mat m = (cv::Mat_<double>(2, 3) << 1, 0, dx, 0, 1, 0.5 * dx), out;
    cv::warpAffine(base, out, m, base.size());
    images.push_back(out);
  }
  for (FeatureKind kind : {FeatureKind::Orb, FeatureKind::Sift, FeatureKind::Akaze}) {
    FeatureTrackOptions o;
    o.kind = kind;
    NullProgress progress;
    auto t = featureTracks(images, o, progress, StopToken());
    ASSERT_TRUE(t.hasValue()) << t.status().message();
    EXPECT_GT(t->tracks.size(), 30u) << static_cast<int>(kind);
    // A pure image shift leaves mismatches along the shift direction on their epipolar
    // lines, so F-verification lets a few through: at most 2 % of the observations.
    int bad = 0, total = 0;
    for (const auto& tr : t->tracks)
      for (size_t k = 0; k < tr.images.size(); ++k) {
        const double dx = tr.images[k] == 0 ? 0.0 : tr.images[k] == 1 ? 7.0 : 15.0;
        const Eigen::Vector2d expected =
            tr.pixels[0] + Eigen::Vector2d(dx, 0.5 * dx) -
            Eigen::Vector2d(tr.images[0] == 0 ? 0.0 : 7.0, tr.images[0] == 0 ? 0.0 : 3.5);
        bad += (tr.pixels[k] - expected).norm() > 2.0 ? 1 : 0;
        ++total;
      }
    EXPECT_LE(bad, 0.02 * total) << static_cast<int>(kind) << ": " << bad << " of " << total;
  }
}

}  // namespace
}  // namespace hew::selfcalib
