#include "sim/TargetRenderer.h"

#include <opencv2/imgproc.hpp>

#include <cmath>

namespace hew::sim {

bool RenderOptions::check(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (!(blurSigmaPx >= 0 && blurSigmaPx <= 20)) return fail("blur must be in [0, 20] px");
  if (!(noiseSigma >= 0 && noiseSigma <= 100)) return fail("noise must be in [0, 100] grey levels");
  if (!(exposure > 0 && exposure <= 10)) return fail("exposure must be in (0, 10]");
  if (supersampling < 1 || supersampling > 4) return fail("supersampling must be 1..4");
  return true;
}

Expected<std::unique_ptr<TargetRenderer>> TargetRenderer::create(
    const targets::TargetLayout& layout, const camera::CameraIntrinsics& camera,
    const RenderOptions& options) {
  std::string why;
  if (!options.check(&why)) return Status::invalidInput(why);
  if (!camera.check(&why)) return Status::invalidInput(why);
  if (camera.width <= 0 || camera.height <= 0 || camera.width > 4096 || camera.height > 4096)
    return Status::invalidInput("image size must be 1..4096 px");
  std::unique_ptr<TargetRenderer> r(new TargetRenderer());
  r->layout_ = layout;
  r->camera_ = camera;
  r->options_ = options;
  // Texture resolution: about 4 texels per image pixel at the print's nearest useful
  // distance (0.15 m at fx), capped in size.
  const double extent = std::max(layout.printMax.x() - layout.printMin.x(),
                                 layout.printMax.y() - layout.printMin.y());
  const double ppm = std::min(4.0 * camera.fx / 0.15, 6000.0 / extent);
  auto tex = targets::renderTargetTexture(layout, ppm);
  if (!tex) return tex.status();
  r->texture_ = std::move(*tex);
  cv::GaussianBlur(r->texture_.image, r->texture_.image, cv::Size(0, 0), 0.7);
  const int s = options.supersampling;
  std::vector<cv::Point2d> px;
  px.reserve(static_cast<size_t>(camera.width) * camera.height * s * s);
  for (int v = 0; v < camera.height * s; ++v)
    for (int u = 0; u < camera.width * s; ++u)
      px.emplace_back((u + 0.5) / s - 0.5, (v + 0.5) / s - 0.5);
  const auto norm = camera.normalise(px);
  r->rays_ = cv::Mat(camera.height * s, camera.width * s, CV_64FC2);
  for (int v = 0, k = 0; v < camera.height * s; ++v)
    for (int u = 0; u < camera.width * s; ++u, ++k)
      r->rays_.at<cv::Vec2d>(v, u) = cv::Vec2d(norm[k].x, norm[k].y);
  return r;
}

cv::Mat TargetRenderer::render(const geometry::Rigid3& cameraFromTarget, std::mt19937& rng) const {
  const int s = options_.supersampling;
  // Plane of the board in the camera frame: points p with n·p = d.
  const Eigen::Vector3d n = cameraFromTarget.rotation().col(2);
  const double d = n.dot(cameraFromTarget.translation());
  const geometry::Rigid3 targetFromCamera = cameraFromTarget.inverse();
  cv::Mat mapX(rays_.rows, rays_.cols, CV_32F), mapY(rays_.rows, rays_.cols, CV_32F);
  const auto& a = texture_.pixelFromBoard;
  for (int v = 0; v < rays_.rows; ++v)
    for (int u = 0; u < rays_.cols; ++u) {
      const cv::Vec2d r = rays_.at<cv::Vec2d>(v, u);
      const Eigen::Vector3d ray(r[0], r[1], 1.0);
      const double denom = n.dot(ray);
      float tx = -1e6f, ty = -1e6f;
      if (std::abs(denom) > 1e-12) {
        const double lambda = d / denom;
        if (lambda > 0) {
          const Eigen::Vector3d p = targetFromCamera * (lambda * ray);
          // Texture coordinates with pixel centres at integers (cv::remap's convention).
          tx = static_cast<float>(a(0, 0) * p.x() + a(0, 1) * p.y() + a(0, 2) - 0.5);
          ty = static_cast<float>(a(1, 0) * p.x() + a(1, 1) * p.y() + a(1, 2) - 0.5);
        }
      }
      mapX.at<float>(v, u) = tx;
      mapY.at<float>(v, u) = ty;
    }
  cv::Mat sampled;
  cv::remap(texture_.image, sampled, mapX, mapY, cv::INTER_LINEAR, cv::BORDER_CONSTANT,
            cv::Scalar(-1));
  // Light: ink/paper levels with exposure; the background where the print is absent.
  cv::Mat f;
  sampled.convertTo(f, CV_32F, 1.0 / 255.0);
  cv::Mat outside;
  cv::remap(cv::Mat(texture_.image.size(), CV_8U, cv::Scalar(255)), outside, mapX, mapY,
            cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::Mat inside;
  outside.convertTo(inside, CV_32F, 1.0 / 255.0);
  cv::Mat light = (options_.black + (options_.white - options_.black) * f) * options_.exposure;
  cv::Mat img = light.mul(inside) + options_.background * options_.exposure * (1.0 - inside);
  cv::Mat down;
  cv::resize(img, down, cv::Size(camera_.width, camera_.height), 0, 0, cv::INTER_AREA);
  if (options_.blurSigmaPx > 0) cv::GaussianBlur(down, down, cv::Size(0, 0), options_.blurSigmaPx);
  if (options_.noiseSigma > 0) {
    std::normal_distribution<float> g(0.0f, static_cast<float>(options_.noiseSigma));
    for (int v = 0; v < down.rows; ++v)
      for (int u = 0; u < down.cols; ++u) down.at<float>(v, u) += g(rng);
  }
  cv::Mat out;
  down.convertTo(out, CV_8U);
  (void)s;
  return out;
}

}  // namespace hew::sim
