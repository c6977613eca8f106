#pragma once
// One image-based servo of thesis chapter 5 on the §5.7 simulated cell, as one object that
// the `servo --sim` command and the GUI's servo page both drive (so that they run the same
// thing): the simulated arm (with case b's twist error), the sensor (exact projections, or
// rendered blob images and the windowed tracker of §5.9), s* taught at the goal (§5.5), the
// controller's model with the errors of the chosen case (ServoScenario.h), and the loop.

#include "base/Progress.h"
#include "base/Status.h"
#include "geometry/Rigid3.h"
#include "servo/BlobTracker.h"
#include "servo/Servo.h"
#include "servo/ServoRobot.h"
#include "servo/ServoScenario.h"

#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

namespace hew::servo {

struct ServoSimOptions {
  ServoOptions servo;  // gain, t_e, tolerance, Jacobian mode, iterations
  ErrorCase errorCase = ErrorCase::A;
  geometry::Rigid3 goalCameraFromGripper = thesisExperiments().front().goalCameraFromGripper;
  geometry::Rigid3 startCameraFromGripper = ServoSetup().startCameraFromGripper;
  bool images = false;  // render the blobs and track them instead of exact projections
  WindowMode window = WindowMode::Fixed;
  int imageSize = 768;                  // rendered image side (px); the centre stays at 256
  double noiseGrey = 1.0;               // rendered image noise σ (grey levels)
  std::ostream* twistStream = nullptr;  // when set, every command is also printed (TwistStream)

  bool check(std::string* why) const;
};

// One recorded image of the run: the state and where the arm really was when it was taken.
struct ServoSimStep {
  ServoState state;
  geometry::Rigid3 trueCameraFromGripper;
};

class ServoSimulation {
 public:
  // InvalidInput for bad options; the teaching error when s* cannot be measured.
  static Expected<std::unique_ptr<ServoSimulation>> create(const ServoSimOptions& options);
  ~ServoSimulation();

  // One step of the loop, recorded in steps(). The step's error ends a run (NotConverged
  // after maxIterations, a diverged error, a lost blob, ...).
  Expected<ServoState> step();
  // Steps until convergence, the step's error (stopReason() says which) or a stop request
  // (Cancelled). `onStep` (optional) sees every recorded step, on the calling thread.
  Status run(ProgressSink& progress, const StopToken& stop,
             const std::function<void(const ServoSimStep&)>& onStep = {});

  const ServoSimOptions& options() const { return options_; }
  const std::vector<Eigen::Vector2d>& goalPx() const;
  const std::vector<ServoSimStep>& steps() const { return steps_; }
  bool converged() const;
  int iterations() const;  // commands sent
  // ‖s* − s‖ of the last image taken (−1 before the first); the last image is in the
  // servo's history even when its step ended the run.
  double finalErrorPx() const;
  const std::string& stopReason() const { return stopReason_; }
  const geometry::Rigid3& trueCameraFromGripper() const;

 private:
  struct Plant;
  explicit ServoSimulation(const ServoSimOptions& options);
  ServoSimOptions options_;
  std::unique_ptr<Plant> plant_;
  std::vector<ServoSimStep> steps_;
  std::string stopReason_ = "not started";
};

}  // namespace hew::servo
