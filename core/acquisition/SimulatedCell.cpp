#include "acquisition/SimulatedCell.h"

#include "acquisition/Clock.h"
#include "geometry/Rotation.h"
#include "session/SessionJson.h"
#include "sim/SyntheticSession.h"

#include <cmath>
#include <cstdio>

namespace hew::acquisition {

namespace {

// camera_from_target of a camera at `eye` (target frame) looking at `at`.
geometry::Rigid3 lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& at,
                        const Eigen::Vector3d& up) {
  const Eigen::Vector3d z = (at - eye).normalized();
  Eigen::Vector3d x = up.cross(z);
  if (x.norm() < 1e-6) x = Eigen::Vector3d::UnitX().cross(z);
  x.normalize();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Matrix3d targetFromCameraRotation;
  targetFromCameraRotation.col(0) = x;
  targetFromCameraRotation.col(1) = y;
  targetFromCameraRotation.col(2) = z;
  return geometry::Rigid3(targetFromCameraRotation, eye).inverse();
}

sim::RenderOptions effectiveRender(const SimulatedCellOptions& o) {
  sim::RenderOptions r = o.render;
  if (o.imageNoisePx >= 0) {
    r.blurSigmaPx = 1.5;
    r.noiseSigma = o.imageNoisePx * (28.0 / 0.3);
  }
  return r;
}

}  // namespace

std::array<Eigen::Vector2d, 4> detectableCorners(const targets::TargetLayout& layout) {
  Eigen::Vector2d lo = layout.printMin, hi = layout.printMax;
  if (!layout.points.empty()) {
    Eigen::Vector2d plo = layout.points[0].head<2>(), phi = plo;
    for (const auto& p : layout.points) {
      plo = plo.cwiseMin(p.head<2>());
      phi = phi.cwiseMax(p.head<2>());
    }
    lo = 0.5 * (lo + plo);
    hi = 0.5 * (hi + phi);
  }
  return {lo, Eigen::Vector2d(hi.x(), lo.y()), hi, Eigen::Vector2d(lo.x(), hi.y())};
}

// ---------------------------------------------------------------------------------------
class SimulatedCell::Camera final : public CameraSource {
 public:
  Camera(SimulatedCell& cell, std::unique_ptr<sim::TargetRenderer> renderer,
         sim::RenderOptions render)
      : cell_(cell),
        renderer_(std::move(renderer)),
        render_(render),
        rng_(cell.options_.seed * 7919u + 17u) {}

  std::string uri() const override { return "sim"; }
  std::string description() const override {
    const auto& c = cell_.options_.camera;
    char b[160];
    std::snprintf(b, sizeof b, "simulated camera %dx%d, fx %.0f px (%s)", c.width, c.height, c.fx,
                  handeye::setupName(cell_.options_.setup));
    return b;
  }

  Status configure(const CameraSettings& s) override {
    std::string why;
    if (!s.check(&why)) return Status::invalidInput(why);
    if (!s.pixelFormat.empty() && s.pixelFormat != "Mono8")
      return Status::invalidInput("the simulated camera renders Mono8 only (asked for '" +
                                  s.pixelFormat + "')");
    if (s.region)
      return Status::invalidInput(
          "the simulated camera has no region setting (its intrinsics are for the full image)");
    if (s.gain && (*s.gain < 0 || *s.gain > 24))
      return Status::invalidInput("simulated gain must be 0..24 dB");
    std::lock_guard<std::mutex> g(mutex_);
    const double exposureUs = s.exposureUs.value_or(exposureUs_);
    const double gain = s.gain.value_or(gainDb_);
    sim::RenderOptions r = render_;
    r.exposure =
        exposureUs / 10000.0 * std::pow(10.0, gain / 20.0);  // 10 ms at 0 dB: paper at grey 225
    auto renderer = sim::TargetRenderer::create(cell_.layout_, cell_.options_.camera, r);
    if (!renderer) return renderer.status();
    renderer_ = std::move(*renderer);
    exposureUs_ = exposureUs;
    gainDb_ = gain;
    return Status::ok();
  }

  CameraSettings settings() const override {
    std::lock_guard<std::mutex> g(mutex_);
    CameraSettings s;
    s.exposureUs = exposureUs_;
    s.gain = gainDb_;
    s.pixelFormat = "Mono8";
    s.region = cv::Rect(0, 0, cell_.options_.camera.width, cell_.options_.camera.height);
    return s;
  }

  Expected<Frame> grab(double) override {
    geometry::Rigid3 actual;
    {
      std::lock_guard<std::mutex> g(cell_.mutex_);
      actual = cell_.actual_;
    }
    const geometry::Rigid3 cameraFromTarget = cell_.cameraFromTargetAt(actual);
    std::lock_guard<std::mutex> g(mutex_);
    Frame f;
    f.stampS = steadyNowS();  // the exposure starts now; the render is the readout
    f.image = renderer_->render(cameraFromTarget, rng_);
    f.index = frames_++;
    return f;
  }

  bool connected() const override { return true; }
  Status reconnect() override { return Status::ok(); }

 private:
  SimulatedCell& cell_;
  std::unique_ptr<sim::TargetRenderer> renderer_;
  sim::RenderOptions render_;
  std::mt19937 rng_;
  double exposureUs_ = 10000.0, gainDb_ = 0.0;
  uint64_t frames_ = 0;
  mutable std::mutex mutex_;
};

// ---------------------------------------------------------------------------------------
class SimulatedCell::Robot final : public RobotPoseSource {
 public:
  explicit Robot(SimulatedCell& cell) : cell_(cell) {}
  std::string uri() const override { return "sim"; }
  Expected<RobotPose> currentPose() override {
    std::lock_guard<std::mutex> g(cell_.mutex_);
    RobotPose p;
    p.baseFromGripper = cell_.commanded_;
    p.stampS = steadyNowS();
    p.status = "simulated";
    return p;
  }
  bool connected() const override { return true; }
  Status reconnect() override { return Status::ok(); }
  std::string status() const override {
    std::lock_guard<std::mutex> g(cell_.mutex_);
    return "simulated robot: " + std::to_string(cell_.moves_) + " move(s)";
  }

 private:
  SimulatedCell& cell_;
};

// ---------------------------------------------------------------------------------------
bool SimulatedCellOptions::check(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (!target.check(why)) return false;
  if (!camera.check(why)) return false;
  if (camera.width <= 0 || camera.height <= 0)
    return fail("the simulated camera needs an image size");
  if (!render.check(why)) return false;
  if (!(std::isfinite(robotNoiseDeg) && std::isfinite(robotNoiseM) && robotNoiseDeg >= 0 &&
        robotNoiseM >= 0 && robotNoiseDeg < 10 && robotNoiseM < 0.1))
    return fail("robot noise must be >= 0 (and below 10 deg / 100 mm)");
  if (!std::isfinite(imageNoisePx) || imageNoisePx > 5)
    return fail("image noise must be at most 5 px (negative: render as given)");
  if (!handEye.allFinite() || !world.allFinite())
    return fail("the truth transforms must be finite");
  return true;
}

SimulatedCellOptions defaultSimulatedCell(handeye::Setup setup) {
  const sim::SyntheticSessionOptions s = sim::defaultSyntheticOptions(setup);
  SimulatedCellOptions o;
  o.setup = setup;
  o.target = s.target;
  o.camera = s.camera;
  o.render = s.render;
  o.handEye = s.handEye;
  o.world = s.world;
  return o;
}

SimulatedCell::~SimulatedCell() = default;

Expected<std::unique_ptr<SimulatedCell>> SimulatedCell::create(const SimulatedCellOptions& o) {
  std::string why;
  if (!o.check(&why)) return Status::invalidInput("simulated cell: " + why);
  auto layout = targets::makeLayout(o.target);
  if (!layout) return layout.status();
  const sim::RenderOptions render = effectiveRender(o);
  if (!render.check(&why)) return Status::invalidInput("simulated cell: " + why);
  auto renderer = sim::TargetRenderer::create(*layout, o.camera, render);
  if (!renderer) return renderer.status();
  std::unique_ptr<SimulatedCell> cell(new SimulatedCell());
  cell->options_ = o;
  cell->layout_ = std::move(*layout);
  cell->robotRng_.seed(o.seed);
  cell->camera_ = std::make_unique<Camera>(*cell, std::move(*renderer), render);
  cell->robot_ = std::make_unique<Robot>(*cell);
  cell->commanded_ = cell->actual_ = cell->homePose();
  return cell;
}

geometry::Rigid3 SimulatedCell::cameraFromTargetAt(const geometry::Rigid3& b) const {
  // Eye-in-hand: A = X⁻¹ B⁻¹ Z with X = gripper_from_camera, Z = base_from_target (section 2.2);
  // eye-to-hand: camera_from_target = base_from_camera⁻¹ · base_from_gripper · gripper_from_target.
  if (options_.setup == handeye::Setup::EyeInHand)
    return options_.handEye.inverse() * b.inverse() * options_.world;
  return options_.handEye.inverse() * b * options_.world;
}

int SimulatedCell::pointsOutOfView(const geometry::Rigid3& cameraFromTarget) const {
  std::vector<Eigen::Vector3d> pc;
  int out = 0;
  for (const auto& p : layout_.points) {
    const Eigen::Vector3d q = cameraFromTarget * p;
    if (q.z() < 0.05)
      ++out;
    else
      pc.push_back(q);
  }
  // The outline a detector needs too (the outer squares), not only the points.
  for (const Eigen::Vector2d& c2 : detectableCorners(layout_)) {
    const Eigen::Vector3d q = cameraFromTarget * Eigen::Vector3d(c2.x(), c2.y(), 0.0);
    if (q.z() < 0.05)
      ++out;
    else
      pc.push_back(q);
  }
  const auto& c = options_.camera;
  for (const auto& px : c.project(pc))
    if (!(px.x >= 2 && px.y >= 2 && px.x <= c.width - 3 && px.y <= c.height - 3)) ++out;
  // The printed face must be towards the camera.
  const Eigen::Vector3d normalInCamera = cameraFromTarget.rotation() * layout_.faceNormal;
  const Eigen::Vector3d centre =
      cameraFromTarget * Eigen::Vector3d(0.5 * (layout_.printMin.x() + layout_.printMax.x()),
                                         0.5 * (layout_.printMin.y() + layout_.printMax.y()), 0.0);
  if (normalInCamera.dot(centre) >= 0) out = static_cast<int>(layout_.points.size());
  return out;
}

Status SimulatedCell::moveTo(const geometry::Rigid3& baseFromGripper) {
  if (!baseFromGripper.allFinite() || !geometry::isRotation(baseFromGripper.rotation(), 1e-6))
    return Status::invalidInput("simulated robot: the target pose is not a finite rigid transform");
  std::lock_guard<std::mutex> g(mutex_);
  std::normal_distribution<double> gauss(0.0, 1.0);
  geometry::Rigid3 actual = baseFromGripper;
  if (options_.robotNoiseDeg > 0 || options_.robotNoiseM > 0) {
    const Eigen::Vector3d dr =
        Eigen::Vector3d(gauss(robotRng_), gauss(robotRng_), gauss(robotRng_)) *
        options_.robotNoiseDeg * M_PI / 180.0;
    const Eigen::Vector3d dt =
        Eigen::Vector3d(gauss(robotRng_), gauss(robotRng_), gauss(robotRng_)) *
        options_.robotNoiseM;
    actual = geometry::Rigid3(baseFromGripper.rotation() * geometry::rotationFromRotationVector(dr),
                              baseFromGripper.translation() + dt);
  }
  const int out = pointsOutOfView(cameraFromTargetAt(actual));
  if (out > 0)
    return Status::invalidInput(
        "simulated robot: refused, the camera would lose the target there (" + std::to_string(out) +
        " of " + std::to_string(layout_.points.size()) + " points out of view)");
  commanded_ = baseFromGripper;
  actual_ = actual;
  ++moves_;
  return Status::ok();
}

CameraSource& SimulatedCell::camera() { return *camera_; }
RobotPoseSource& SimulatedCell::robot() { return *robot_; }

size_t SimulatedCell::moves() const {
  std::lock_guard<std::mutex> g(mutex_);
  return moves_;
}

geometry::Rigid3 SimulatedCell::homePose() const {
  const auto& c = options_.camera;
  const Eigen::Vector3d centre(0.5 * (layout_.printMin.x() + layout_.printMax.x()),
                               0.5 * (layout_.printMin.y() + layout_.printMax.y()), 0.0);
  const double extent = (layout_.printMax - layout_.printMin).norm();
  const double distance = c.fx * extent / (0.75 * std::hypot(c.width, c.height));
  const Eigen::Vector3d normal = layout_.faceNormal;
  const Eigen::Vector3d up = std::abs(normal.dot(Eigen::Vector3d::UnitY())) < 0.9
                                 ? Eigen::Vector3d::UnitY()
                                 : Eigen::Vector3d::UnitX();
  // Tilted by 25°: near fronto-parallel views determine the board's tilt poorly (and IPPE's
  // two solutions are closest there).
  const Eigen::Vector3d tangent = up.cross(normal).normalized();
  const Eigen::Vector3d dir =
      geometry::rotationFromAxisAngle(tangent, 25.0 * M_PI / 180.0) * normal;
  const geometry::Rigid3 cameraFromTarget = lookAt(centre + distance * dir, centre, up);
  if (options_.setup == handeye::Setup::EyeInHand)
    return options_.world * cameraFromTarget.inverse() * options_.handEye.inverse();
  return options_.handEye * cameraFromTarget * options_.world.inverse();
}

nlohmann::json SimulatedCell::groundTruth() const {
  const bool inHand = options_.setup == handeye::Setup::EyeInHand;
  const sim::RenderOptions r = effectiveRender(options_);
  return {
      {"format", "handeye-workbench-ground-truth"},
      {"setup", handeye::setupName(options_.setup)},
      {inHand ? "gripper_from_camera" : "base_from_camera",
       session::rigidToJson16(options_.handEye)},
      {inHand ? "base_from_target" : "gripper_from_target", session::rigidToJson16(options_.world)},
      {"camera", session::intrinsicsToJson(options_.camera)},
      {"target", session::targetToJson(options_.target)},
      {"robot_noise",
       {{"rotation_deg_sigma", options_.robotNoiseDeg},
        {"translation_m_sigma", options_.robotNoiseM}}},
      {"render",
       {{"blur_sigma_px", r.blurSigmaPx},
        {"noise_sigma_grey", r.noiseSigma},
        {"exposure", r.exposure},
        {"supersampling", r.supersampling}}},
      {"image_noise_px", options_.imageNoisePx},
      {"seed", options_.seed},
      {"generator", "handeye-workbench simulated cell"}};
}

nlohmann::json SimulatedCell::truthSample(const std::string& id) const {
  geometry::Rigid3 actual;
  {
    std::lock_guard<std::mutex> g(mutex_);
    actual = actual_;
  }
  return {{"id", id},
          {"base_from_gripper_true", session::rigidToJson16(actual)},
          {"camera_from_target", session::rigidToJson16(cameraFromTargetAt(actual))}};
}

}  // namespace hew::acquisition
