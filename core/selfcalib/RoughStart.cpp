#include "selfcalib/RoughStart.h"

#include "geometry/Rotation.h"

#include <Eigen/SVD>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

#include <cmath>

namespace hew::selfcalib {

namespace {

// Normalised coordinates K⁻¹ p of the tracks seen in image 0 and image i.
void shared(const TrackSet& tracks, int i, const Eigen::Matrix3d& kInv, std::vector<cv::Point2d>* a,
            std::vector<cv::Point2d>* b, std::vector<int>* trackIds) {
  for (size_t j = 0; j < tracks.tracks.size(); ++j) {
    const Track& t = tracks.tracks[j];
    int o0 = -1, oi = -1;
    for (size_t o = 0; o < t.images.size(); ++o) {
      if (t.images[o] == 0) o0 = static_cast<int>(o);
      if (t.images[o] == i) oi = static_cast<int>(o);
    }
    if (o0 < 0 || oi < 0) continue;
    const Eigen::Vector2d p =
        (kInv * t.pixels[static_cast<size_t>(o0)].homogeneous()).hnormalized();
    const Eigen::Vector2d q =
        (kInv * t.pixels[static_cast<size_t>(oi)].homogeneous()).hnormalized();
    a->emplace_back(p.x(), p.y());
    b->emplace_back(q.x(), q.y());
    if (trackIds) trackIds->push_back(static_cast<int>(j));
  }
}

Eigen::Matrix3d toEigen(const cv::Mat& m) {
  Eigen::Matrix3d e;
  cv::cv2eigen(m, e);
  return e;
}

// One camera motion from the plane: the decomposition whose angle is nearest the robot's.
bool planarMotion(const cv::Mat& h, const std::vector<cv::Point2d>& a,
                  const std::vector<cv::Point2d>& b, double robotAngle, Eigen::Matrix3d* r,
                  Eigen::Vector3d* tOverD, Eigen::Vector3d* n) {
  std::vector<cv::Mat> rs, ts, ns;
  cv::decomposeHomographyMat(h, cv::Mat::eye(3, 3, CV_64F), rs, ts, ns);
  std::vector<cv::Point2f> af(a.begin(), a.end()), bf(b.begin(), b.end());
  std::vector<int> good;
  cv::filterHomographyDecompByVisibleRefpoints(rs, ns, af, bf, good);
  if (good.empty())
    for (size_t k = 0; k < rs.size(); ++k) good.push_back(static_cast<int>(k));
  double best = 1e300;
  for (int k : good) {
    const Eigen::Matrix3d rk = toEigen(rs[static_cast<size_t>(k)]);
    const double gap = std::abs(geometry::rotationAngle(rk) - robotAngle);
    if (gap >= best) continue;
    best = gap;
    *r = rk;
    cv::cv2eigen(ts[static_cast<size_t>(k)], *tOverD);
    cv::cv2eigen(ns[static_cast<size_t>(k)], *n);
  }
  return best < 1e300;
}

// R_X from a_i = R_X b_i (rotation vectors of A_1i and B_1i), Procrustes.
Eigen::Matrix3d rotationFromAxes(const std::vector<Eigen::Vector3d>& a,
                                 const std::vector<Eigen::Vector3d>& b) {
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  for (size_t i = 0; i < a.size(); ++i) h += a[i] * b[i].transpose();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  d(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1.0 : 1.0;
  return svd.matrixU() * d * svd.matrixV().transpose();
}

}  // namespace

double planarityRmsPx(const TrackSet& tracks) {
  double worst = 0.0;
  for (int i = 1; i < tracks.imageCount; ++i) {
    std::vector<cv::Point2d> a, b;
    shared(tracks, i, Eigen::Matrix3d::Identity(), &a, &b, nullptr);
    if (a.size() < 8) continue;
    const cv::Mat h = cv::findHomography(a, b, 0);
    if (h.empty()) continue;
    const Eigen::Matrix3d he = toEigen(h);
    double sum = 0.0;
    for (size_t k = 0; k < a.size(); ++k)
      sum += ((he * Eigen::Vector3d(a[k].x, a[k].y, 1.0)).hnormalized() -
              Eigen::Vector2d(b[k].x, b[k].y))
                 .squaredNorm();
    worst = std::max(worst, std::sqrt(sum / static_cast<double>(a.size())));
  }
  return worst;
}

Expected<RoughStart> roughStart(const TrackSet& tracks,
                                const std::vector<geometry::Rigid3>& motions,
                                const Intrinsics5& approx, bool planar) {
  const Eigen::Matrix3d kInv = approx.matrix().inverse();
  const double pxScale = std::abs(approx.alphaV);
  RoughStart out;
  std::vector<Eigen::Vector3d> axesA, axesB, tUnit;
  std::vector<int> used;
  for (int i = 1; i < tracks.imageCount; ++i) {
    std::vector<cv::Point2d> a, b;
    shared(tracks, i, kInv, &a, &b, nullptr);
    if (a.size() < 8) continue;
    Eigen::Matrix3d r;
    Eigen::Vector3d t;
    if (planar) {
      const cv::Mat h = cv::findHomography(a, b, cv::RANSAC, 3.0 / pxScale);
      Eigen::Vector3d n;
      if (h.empty() ||
          !planarMotion(h, a, b,
                        geometry::rotationAngle(motions[static_cast<size_t>(i)].rotation()), &r, &t,
                        &n))
        continue;
      if (used.empty()) out.planeNormalInCamera1 = n;
    } else {
      cv::Mat mask, rc, tc;
      const cv::Mat e = cv::findEssentialMat(a, b, 1.0, cv::Point2d(0, 0), cv::RANSAC, 0.999,
                                             2.0 / pxScale, mask);
      if (e.rows != 3 || e.cols != 3) continue;
      cv::recoverPose(e, a, b, rc, tc, 1.0, cv::Point2d(0, 0), mask);
      r = toEigen(rc);
      cv::cv2eigen(tc, t);
    }
    axesA.push_back(geometry::rotationVectorFromRotation(r));
    axesB.push_back(
        geometry::rotationVectorFromRotation(motions[static_cast<size_t>(i)].rotation()));
    tUnit.push_back(t);
    used.push_back(i);
  }
  if (used.size() < 2)
    return Status::degenerate("too few images share enough tracks with image 1 for a rough start");
  const Eigen::Matrix3d rX = rotationFromAxes(axesA, axesB);
  // (R_A − I) t_X + s_i t̂_A = R_X t_B; planar: one scale s = d for all (t/d from the homography).
  const int scales = planar ? 1 : static_cast<int>(used.size());
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(3 * static_cast<long>(used.size()), 3 + scales);
  Eigen::VectorXd rhs(3 * static_cast<long>(used.size()));
  for (size_t k = 0; k < used.size(); ++k) {
    const geometry::Rigid3& b = motions[static_cast<size_t>(used[k])];
    const Eigen::Matrix3d rA = rX * b.rotation() * rX.transpose();  // the consistent A rotation
    m.block<3, 3>(3 * static_cast<long>(k), 0) = rA - Eigen::Matrix3d::Identity();
    m.block<3, 1>(3 * static_cast<long>(k), 3 + (planar ? 0 : static_cast<long>(k))) = tUnit[k];
    rhs.segment<3>(3 * static_cast<long>(k)) = rX * b.translation();
  }
  const Eigen::VectorXd x = m.colPivHouseholderQr().solve(rhs);
  out.cameraFromGripper = geometry::Rigid3(rX, x.head<3>());
  if (planar) {
    out.planeDistanceM = x(3);
    if (!(out.planeDistanceM > 0.0))
      return Status::degenerate("the planar rough start put the plane behind the camera");
    // Points: each track's first observation back-projected onto the plane (in that camera).
    const geometry::Rigid3 gripperFromCamera = out.cameraFromGripper.inverse();
    for (const auto& t : tracks.tracks) {
      const auto k = static_cast<size_t>(t.images.front());
      const geometry::Rigid3 a =
          out.cameraFromGripper * motions[k] * gripperFromCamera;  // camera_k_from_camera_1
      const Eigen::Vector3d nk = a.rotation() * out.planeNormalInCamera1;
      const double dk = out.planeDistanceM + nk.dot(a.translation());
      const Eigen::Vector3d ray = kInv * t.pixels.front().homogeneous();
      const Eigen::Vector3d inCamera = dk * ray / nk.dot(ray);
      out.pointsInGripper.push_back(motions[k].inverse() * (gripperFromCamera * inCamera));
    }
  }
  return out;
}

}  // namespace hew::selfcalib
