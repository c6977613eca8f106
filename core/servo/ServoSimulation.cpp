#include "servo/ServoSimulation.h"

#include "servo/GoalPattern.h"
#include "servo/RenderedBlobCamera.h"

namespace hew::servo {

bool ServoSimOptions::check(std::string* why) const {
  if (!servo.check(why)) return false;
  if (images && imageSize < 64) return *why = "the rendered image must be at least 64 px", false;
  if (images && !(noiseGrey >= 0)) return *why = "the image noise must be ≥ 0", false;
  return true;
}

// What the servo talks to; the arm outlives the sensor and the stream that refer to it.
struct ServoSimulation::Plant {
  ServoSetup setup;
  Perturbation perturbation;
  std::unique_ptr<SimulatedArm> arm;
  std::unique_ptr<FeatureSensor> sensor;
  std::unique_ptr<TwistStream> stream;
  std::vector<Eigen::Vector2d> goalPx;
  std::unique_ptr<Servo> servo;

  std::unique_ptr<FeatureSensor> makeSensor(const ServoSimOptions& o, const geometry::Rigid3& at,
                                            unsigned seed) const {
    if (!o.images)
      return std::make_unique<SimulatedCamera>(*arm, setup.intrinsics, setup.pointsInGripper);
    BlobRenderOptions render;
    render.width = render.height = o.imageSize;
    render.noiseSigma = o.noiseGrey;
    BlobTrackerOptions tracking;
    tracking.mode = o.window;
    // The tracker's first windows: where the model puts the blobs at this pose.
    auto guess = goalFromModel(setup.intrinsics, at, setup.pointsInGripper);
    return std::make_unique<RenderedBlobCamera>(
        *arm, setup.intrinsics, setup.pointsInGripper, render, tracking,
        guess ? *guess : std::vector<Eigen::Vector2d>{}, seed);
  }
};

ServoSimulation::ServoSimulation(const ServoSimOptions& options)
    : options_(options), plant_(std::make_unique<Plant>()) {}

ServoSimulation::~ServoSimulation() = default;

Expected<std::unique_ptr<ServoSimulation>> ServoSimulation::create(const ServoSimOptions& o) {
  std::string why;
  if (!o.check(&why)) return Status::invalidInput(why);
  std::unique_ptr<ServoSimulation> sim(new ServoSimulation(o));
  Plant& p = *sim->plant_;
  p.setup.startCameraFromGripper = o.startCameraFromGripper;
  p.perturbation = perturbationFor(o.errorCase);
  p.arm = std::make_unique<SimulatedArm>(o.goalCameraFromGripper, p.perturbation.twistScale);
  // s* taught at the goal (§5.5: the true image there), then the arm goes to the start.
  auto goalPx = goalByTeaching(*p.makeSensor(o, o.goalCameraFromGripper, 1));
  if (!goalPx) return goalPx.status();
  p.goalPx = *goalPx;
  p.arm->setCameraFromGripper(o.startCameraFromGripper);
  p.sensor = p.makeSensor(o, o.startCameraFromGripper, 2);
  ServoRobot* robot = p.arm.get();
  if (o.twistStream != nullptr) {
    p.stream = std::make_unique<TwistStream>(*o.twistStream, p.arm.get());
    robot = p.stream.get();
  }
  auto servo =
      Servo::create(o.servo, perturbedModel(p.setup, p.perturbation), p.goalPx, *p.sensor, *robot);
  if (!servo) return servo.status();
  p.servo = std::move(*servo);
  sim->stopReason_ = "running";
  return sim;
}

Expected<ServoState> ServoSimulation::step() {
  const geometry::Rigid3 at = plant_->arm->cameraFromGripper();
  auto state = plant_->servo->step();
  if (!state) {
    stopReason_ = state.status().toString();
    return state.status();
  }
  steps_.push_back({*state, at});
  if (state->converged) stopReason_ = "converged";
  return state;
}

Status ServoSimulation::run(ProgressSink& progress, const StopToken& stop,
                            const std::function<void(const ServoSimStep&)>& onStep) {
  const int maxIterations = std::max(1, options_.servo.maxIterations);
  while (!converged()) {
    if (stop.stopRequested()) {
      stopReason_ = "stopped by the user";
      return Status::cancelled("servo stopped by the user");
    }
    auto state = step();
    if (!state) return Status::ok();  // the run ended; stopReason() says why
    if (onStep) onStep(steps_.back());
    progress.report(static_cast<double>(iterations()) / maxIterations,
                    "‖s* − s‖ = " + std::to_string(state->errorNormPx) + " px");
  }
  return Status::ok();
}

const std::vector<Eigen::Vector2d>& ServoSimulation::goalPx() const { return plant_->goalPx; }
bool ServoSimulation::converged() const { return plant_->servo->converged(); }
int ServoSimulation::iterations() const { return plant_->servo->iterations(); }
const geometry::Rigid3& ServoSimulation::trueCameraFromGripper() const {
  return plant_->arm->cameraFromGripper();
}

double ServoSimulation::finalErrorPx() const {
  const auto& history = plant_->servo->history();
  return history.empty() ? -1.0 : history.back().errorNormPx;
}

}  // namespace hew::servo
