// `handeye-workbench servo --sim ...`: one image-based servo of thesis chapter 5 run
// headless on the §5.7 simulated cell (docs/servo.md). Writes the trajectory as CSV and/or
// JSON (units in the keys). Exit codes: 0 converged, 1 not converged, 2 bad input.
#include "cli/Command.h"
#include "cli/JsonOutput.h"
#include "servo/ServoSimulation.h"

#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace hew::cli {
namespace {

struct ServoArgs {
  bool sim = false, images = false, printTwists = false;
  int experiment = 1;
  std::vector<double> goalDeg, goalCm, startDeg = {0, 0, 0}, startCm = {0, 0, 150};
  std::string jacobian = "variable", errorCase = "a", window = "fixed", csv, json;
  double gain = 0.5, periodS = 0.1, tolerancePx = 0.5, noise = 1.0;
  int maxIterations = 1000, imageSize = 768;
};

nlohmann::json stateToJson(const servo::ServoSimStep& step) {
  const servo::ServoState& s = step.state;
  nlohmann::json px = nlohmann::json::array(), e = nlohmann::json::array();
  for (const auto& p : s.featuresPx) px.push_back({p.x(), p.y()});
  for (int i = 0; i < s.errorPx.size(); ++i) e.push_back(s.errorPx(i));
  const auto& t = s.twistInGripper;
  return {{"iteration", s.iteration},
          {"error_norm_px", s.errorNormPx},
          {"features_px", px},
          {"error_px", e},
          {"twist_gripper",
           {{"v_m_per_s", {t(0), t(1), t(2)}}, {"omega_rad_per_s", {t(3), t(4), t(5)}}}},
          {"camera_from_gripper_true", rigidToJson(step.trueCameraFromGripper)},
          {"camera_from_gripper_estimated", rigidToJson(s.estimatedCameraFromGripper)},
          {"converged", s.converged}};
}

std::string trajectoryCsv(const std::vector<servo::ServoSimStep>& steps) {
  std::ostringstream csv;
  csv << std::setprecision(10) << "iteration,error_norm_px";
  const size_t n = steps.empty() ? 0 : steps.front().state.featuresPx.size();
  for (size_t i = 1; i <= n; ++i) csv << ",u" << i << "_px,v" << i << "_px";
  csv << ",vx_m_per_s,vy_m_per_s,vz_m_per_s,wx_rad_per_s,wy_rad_per_s,wz_rad_per_s,x_true_m,y_true_"
         "m,z_true_m\n";
  for (const auto& step : steps) {
    const auto& s = step.state;
    csv << s.iteration << ',' << s.errorNormPx;
    for (const auto& p : s.featuresPx) csv << ',' << p.x() << ',' << p.y();
    for (int i = 0; i < 6; ++i) csv << ',' << s.twistInGripper(i);
    const Eigen::Vector3d x = step.trueCameraFromGripper.translation();
    csv << ',' << x.x() << ',' << x.y() << ',' << x.z() << '\n';
  }
  return csv.str();
}

bool parseArgs(const ServoArgs& a, servo::ServoSimOptions* sim, std::string* why) {
  if (!a.sim) return *why = "only the simulated cell is supported: pass --sim", false;
  servo::ServoOptions* o = &sim->servo;
  if (a.jacobian != "variable" && a.jacobian != "constant")
    return *why = "--jacobian must be variable or constant", false;
  o->jacobian =
      a.jacobian == "variable" ? servo::JacobianMode::Variable : servo::JacobianMode::Constant;
  if (a.errorCase.size() != 1 || a.errorCase[0] < 'a' || a.errorCase[0] > 'f')
    return *why = "--case must be one of a b c d e f (§5.7)", false;
  sim->errorCase = static_cast<servo::ErrorCase>(a.errorCase[0] - 'a');
  if (a.window != "fixed" && a.window != "depth-adapted")
    return *why = "--window must be fixed or depth-adapted", false;
  sim->window = a.window == "fixed" ? servo::WindowMode::Fixed : servo::WindowMode::DepthAdapted;
  sim->images = a.images, sim->imageSize = a.imageSize, sim->noiseGrey = a.noise;
  o->gain = a.gain, o->periodS = a.periodS, o->tolerancePx = a.tolerancePx,
  o->maxIterations = a.maxIterations;
  if (!sim->check(why)) return false;
  auto vec3 = [](const std::vector<double>& v) { return Eigen::Vector3d(v[0], v[1], v[2]); };
  for (const auto* v : {&a.goalDeg, &a.goalCm, &a.startDeg, &a.startCm})
    if (!v->empty() && v->size() != 3)
      return *why = "poses take three numbers: --goal-deg A,B,C --goal-cm X,Y,Z", false;
  if (a.experiment < 1 || a.experiment > 3) return *why = "--experiment must be 1, 2 or 3", false;
  sim->goalCameraFromGripper = servo::thesisExperiments()[a.experiment - 1].goalCameraFromGripper;
  if (!a.goalDeg.empty() || !a.goalCm.empty()) {
    if (a.goalDeg.empty() || a.goalCm.empty())
      return *why = "give both --goal-deg and --goal-cm", false;
    sim->goalCameraFromGripper = servo::poseFromDegCm(vec3(a.goalDeg), vec3(a.goalCm));
  }
  sim->startCameraFromGripper = servo::poseFromDegCm(vec3(a.startDeg), vec3(a.startCm));
  if (a.printTwists) sim->twistStream = &std::cout;
  return true;
}

int runServoCommand(const ServoArgs& a) {
  servo::ServoSimOptions o;
  std::string why;
  if (!parseArgs(a, &o, &why)) {
    std::cerr << "error: " << why << "\n";
    return 2;
  }
  auto sim = servo::ServoSimulation::create(o);
  if (!sim) {
    std::cerr << "error: " << sim.status().message() << "\n";
    return 2;
  }
  NullProgress progress;
  (void)(*sim)->run(progress, StopToken());
  const bool ok = (*sim)->converged();
  const double finalPx = (*sim)->finalErrorPx();
  const std::string& reason = (*sim)->stopReason();
  std::cerr << (ok ? "converged" : "not converged") << " after " << (*sim)->iterations()
            << " iterations, ‖s* − s‖ = " << finalPx << " px (" << reason << ")\n";
  if (!a.csv.empty()) {
    std::ofstream f(a.csv);
    if (!(f << trajectoryCsv((*sim)->steps()))) {
      std::cerr << "error: cannot write " << a.csv << "\n";
      return 2;
    }
    std::cerr << "wrote " << a.csv << "\n";
  }
  nlohmann::json traj = nlohmann::json::array();
  for (const auto& step : (*sim)->steps()) traj.push_back(stateToJson(step));
  nlohmann::json goalJson = nlohmann::json::array();
  for (const auto& g : (*sim)->goalPx()) goalJson.push_back({g.x(), g.y()});
  const nlohmann::json j = {{"converged", ok},
                            {"iterations", (*sim)->iterations()},
                            {"final_error_px", finalPx},
                            {"stop_reason", reason},
                            {"jacobian", a.jacobian},
                            {"error_case", a.errorCase},
                            {"gain", o.servo.gain},
                            {"period_s", o.servo.periodS},
                            {"tolerance_px", o.servo.tolerancePx},
                            {"images", a.images},
                            {"window", a.images ? a.window : "none"},
                            {"goal_px", goalJson},
                            {"camera_from_gripper_goal", rigidToJson(o.goalCameraFromGripper)},
                            {"camera_from_gripper_start", rigidToJson(o.startCameraFromGripper)},
                            {"trajectory", traj}};
  // With --print-twists stdout carries the twist stream only: "wrote PATH" goes to stderr.
  if (!a.json.empty()) {
    std::string err;
    if (!writeJsonFile(a.json, j, &err)) {
      std::cerr << "error: " << err << "\n";
      return 2;
    }
    std::cerr << "wrote " << a.json << "\n";
  }
  return ok ? 0 : 1;
}

}  // namespace

void registerServoCommand(CLI::App& app, CommandContext& context) {
  auto a = std::make_shared<ServoArgs>();
  CLI::App* cmd = app.add_subcommand(
      "servo", "Thesis chapter 5: one image-based visual servo on the simulated cell");
  cmd->add_flag("--sim", a->sim, "run on the §5.7 simulated cell (required)");
  cmd->add_option("--experiment", a->experiment, "goal of §5.7 experiment 1, 2 or 3")
      ->capture_default_str();
  cmd->add_option("--goal-deg", a->goalDeg, "goal orientation [a,b,c] deg, R = Rz(c) Ry(b) Rx(a)")
      ->delimiter(',');
  cmd->add_option("--goal-cm", a->goalCm, "goal position [x,y,z] cm, camera frame")->delimiter(',');
  cmd->add_option("--start-deg", a->startDeg, "start orientation deg")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--start-cm", a->startCm, "start position cm")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--jacobian", a->jacobian,
                  "variable (from the pose every step) or constant (at the goal)")
      ->capture_default_str();
  cmd->add_option("--case", a->errorCase, "§5.7 error case a (ideal) .. f (all errors)")
      ->capture_default_str();
  cmd->add_option("--gain", a->gain, "g of eq. 5.34")->capture_default_str();
  cmd->add_option("--period-s", a->periodS, "sampling period t_e")->capture_default_str();
  cmd->add_option("--tolerance-px", a->tolerancePx, "stop at ‖s* − s‖ below this")
      ->capture_default_str();
  cmd->add_option("--max-iterations", a->maxIterations, "give up after this many commands")
      ->capture_default_str();
  cmd->add_flag("--images", a->images,
                "render the blobs and track them (§5.9) instead of exact projections");
  cmd->add_option("--window", a->window, "tracking windows: fixed or depth-adapted")
      ->capture_default_str();
  cmd->add_option("--image-size", a->imageSize, "rendered image side, px (centre stays at 256)")
      ->capture_default_str();
  cmd->add_option("--noise", a->noise, "rendered image noise σ, grey levels")
      ->capture_default_str();
  cmd->add_flag("--print-twists", a->printTwists,
                "print the commanded twists on stdout, one JSON line each (what a real arm's "
                "controller takes)");
  cmd->add_option("--csv", a->csv, "write the trajectory CSV here");
  cmd->add_option("--json", a->json, "write the result and trajectory JSON here");
  cmd->callback([a, &context] { context.exitCode = runServoCommand(*a); });
}

}  // namespace hew::cli
