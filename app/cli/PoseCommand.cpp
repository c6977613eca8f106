// `handeye-workbench pose`: camera/object pose from one image (thesis chapter 4) with the
// thesis' iterations, the nonlinear refinement and OpenCV's solvePnP side by side.
// Exit codes: 0 a pose from at least one requested method; 1 no method gave a pose
// (collinear or coplanar-degenerate model, divergence, points behind the camera, image
// points that do not fit); 2 bad input (files, ids, fewer than 4 points, intrinsics).
#include "base/NumberParse.h"
#include "cli/Command.h"
#include "cli/JsonOutput.h"
#include "pose/PinholeIntrinsics.h"
#include "pose/PoseSolver.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <sstream>

namespace hew::cli {
namespace {

struct PoseArgs {
  std::string model, imagePoints, intrinsics, method = "all", json;
};

std::string trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}

bool parseNumber(const std::string& text, double* value) { return parseFiniteNumber(text, value); }

struct Row {
  std::string id;
  std::vector<double> values;
};

// CSV rows `id,v1,...,vk`; '#' comments and blank lines skipped, a first line whose numbers
// do not parse is taken as a header.
Expected<std::vector<Row>> readRows(const std::string& path, size_t columns, const char* what) {
  std::ifstream in(path);
  if (!in) return Status::ioError("cannot open " + std::string(what) + " file '" + path + "'");
  std::vector<Row> rows;
  std::string line;
  int lineNo = 0;
  bool first = true;
  while (std::getline(in, line)) {
    ++lineNo;
    line = trim(line);
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> fields;
    std::stringstream ss(line);
    std::string f;
    while (std::getline(ss, f, ',')) fields.push_back(trim(f));
    Row row;
    bool numeric = fields.size() == columns + 1;
    for (size_t i = 1; numeric && i < fields.size(); ++i) {
      double v = 0.0;
      numeric = parseNumber(fields[i], &v) && std::isfinite(v);
      row.values.push_back(v);
    }
    if (!numeric) {
      if (first) {
        first = false;
        continue;  // header
      }
      return Status::invalidInput(path + ":" + std::to_string(lineNo) + ": expected " +
                                  std::to_string(columns + 1) + " comma-separated fields (id and " +
                                  std::to_string(columns) + " finite numbers) in the " + what +
                                  " file, got '" + line + "'");
    }
    first = false;
    row.id = fields[0];
    rows.push_back(std::move(row));
  }
  return rows;
}

double timeUs(const std::function<void()>& run) {
  using clock = std::chrono::steady_clock;
  double best = INFINITY, total = 0.0;
  for (int rep = 0; rep < 200 && total < 2e4; ++rep) {
    const auto t0 = clock::now();
    run();
    const double us = std::chrono::duration<double, std::micro>(clock::now() - t0).count();
    best = std::min(best, us);
    total += us;
  }
  return best;
}

const char* codeName(StatusCode c) {
  switch (c) {
    case StatusCode::InvalidInput:
      return "invalid-input";
    case StatusCode::Degenerate:
      return "degenerate";
    case StatusCode::NotConverged:
      return "not-converged";
    default:
      return "error";
  }
}

int runPose(const PoseArgs& a) {
  using namespace pose;
  auto intrinsics = PinholeIntrinsics::parse(a.intrinsics);
  if (!intrinsics) {
    std::cerr << "error: " << intrinsics.status().message() << "\n";
    return 2;
  }
  std::vector<PoseMethod> methods;
  if (a.method == "all") {
    methods = {PoseMethod::WeakPerspective, PoseMethod::Paraperspective, PoseMethod::Nonlinear,
               PoseMethod::OpenCvIterative, PoseMethod::OpenCvSqpnp};
  } else if (auto m = poseMethodFromName(a.method)) {
    methods = {*m};
  } else {
    std::cerr
        << "error: --method must be weak-perspective, paraperspective, nonlinear, "
           "opencv-iterative, "
           "opencv-sqpnp or all (also: paraperspective-orthogonal, opencv-epnp, opencv-ippe), not '"
        << a.method << "'\n";
    return 2;
  }
  auto model = readRows(a.model, 3, "model (id,X,Y,Z in metres)");
  if (!model) {
    std::cerr << "error: " << model.status().message() << "\n";
    return 2;
  }
  auto image = readRows(a.imagePoints, 2, "image points (id,u,v in pixels)");
  if (!image) {
    std::cerr << "error: " << image.status().message() << "\n";
    return 2;
  }
  std::map<std::string, size_t> modelById;
  for (size_t i = 0; i < model->size(); ++i)
    if (!modelById.emplace((*model)[i].id, i).second) {
      std::cerr << "error: id '" << (*model)[i].id << "' appears twice in " << a.model << "\n";
      return 2;
    }
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector2d> pixels;
  std::vector<std::string> ids, unknown;
  std::map<std::string, bool> seen;
  for (const Row& r : *image) {
    if (seen[r.id]) {
      std::cerr << "error: id '" << r.id << "' appears twice in " << a.imagePoints << "\n";
      return 2;
    }
    seen[r.id] = true;
    if (std::abs(r.values[0]) > kMaxPixel || std::abs(r.values[1]) > kMaxPixel) {
      std::cerr << "error: " << a.imagePoints << ": image point '" << r.id
                << "' is beyond 10^6 px: give pixel coordinates\n";
      return 2;
    }
    auto it = modelById.find(r.id);
    if (it == modelById.end()) {
      unknown.push_back(r.id);
      continue;
    }
    const Row& m = (*model)[it->second];
    points.emplace_back(m.values[0], m.values[1], m.values[2]);
    pixels.emplace_back(r.values[0], r.values[1]);
    ids.push_back(r.id);
  }
  if (!unknown.empty()) {
    std::cerr << "error: " << unknown.size() << " image point id(s) not in the model " << a.model
              << ":";
    for (size_t i = 0; i < unknown.size() && i < 10; ++i) std::cerr << " " << unknown[i];
    std::cerr << (unknown.size() > 10 ? " ..." : "")
              << " (ids must match between --model and --image-points)\n";
    return 2;
  }
  if (points.size() < 4) {
    std::cerr << "error: a pose needs at least 4 image points with a model point, got "
              << points.size() << "\n";
    return 2;
  }
  if (points.size() < model->size())
    std::cout << "note: " << model->size() - points.size()
              << " model point(s) without an image point, unused\n";

  PoseOptions options;
  nlohmann::json results = nlohmann::json::array();
  int ok = 0, invalid = 0;
  std::printf("%zu correspondences, intrinsics fx=%g fy=%g cx=%g cy=%g%s\n", points.size(),
              intrinsics->fx, intrinsics->fy, intrinsics->cx, intrinsics->cy,
              intrinsics->hasDistortion() ? " (distorted)" : "");
  std::printf("%-28s %6s %10s %10s %12s  %s\n", "method", "iters", "rms_px", "time_us",
              "distance_m", "note");
  for (PoseMethod m : methods) {
    Expected<PoseResult> r = estimatePose(m, points, pixels, *intrinsics, options);
    nlohmann::json e;
    e["method"] = poseMethodName(m);
    if (!r) {
      e["ok"] = false;
      e["error"] = r.status().message();
      e["error_code"] = codeName(r.status().code());
      if (r.status().code() == StatusCode::InvalidInput) ++invalid;
      std::printf("%-28s %6s %10s %10s %12s  failed\n", poseMethodName(m), "-", "-", "-", "-");
      std::cerr << poseMethodName(m) << ": " << r.status().message() << "\n";
      results.push_back(e);
      continue;
    }
    ++ok;
    const double us = timeUs([&] { (void)estimatePose(m, points, pixels, *intrinsics, options); });
    e["ok"] = true;
    e["transforms"] = {{"camera_from_object", rigidToJson(r->cameraFromObject)},
                       {"object_from_camera", rigidToJson(r->cameraFromObject.inverse())}};
    e["details"] = {{"camera_from_object", rigidDetailsToJson(r->cameraFromObject)}};
    e["iterations"] = r->iterations;
    e["converged"] = r->converged;
    e["reprojection_px_rms"] = r->reprojectionRmsPx;
    e["reprojection_px_max"] = r->reprojectionMaxPx;
    e["time_us"] = us;
    e["coplanar"] = r->coplanar;
    if (r->referencePoint >= 0) e["reference_point_id"] = ids[r->referencePoint];
    std::string note = r->converged ? "" : "not converged";
    if (r->coplanar) {
      nlohmann::json sols = nlohmann::json::array();
      for (const PoseSolution& s : r->solutions)
        sols.push_back({{"camera_from_object", rigidToJson(s.cameraFromObject)},
                        {"reprojection_px_rms", s.reprojectionRmsPx},
                        {"reprojection_px_max", s.reprojectionMaxPx},
                        {"iterations", s.iterations}});
      e["solutions"] = sols;
      e["ambiguous"] = r->ambiguous;
      char buf[96];
      std::snprintf(buf, sizeof buf, "coplanar: %zu solution(s)%s", r->solutions.size(),
                    r->ambiguous ? ", AMBIGUOUS (both fit within 1 px)" : "");
      note += buf;
      if (r->solutions.size() == 2) {
        std::snprintf(buf, sizeof buf, "; second %.3f px", r->solutions[1].reprojectionRmsPx);
        note += buf;
      }
    }
    const bool opencv = std::string(poseMethodName(m)).rfind("opencv", 0) == 0;
    std::printf("%-28s %6s %10.4f %10.2f %12.5f  %s\n", poseMethodName(m),
                opencv ? "-" : std::to_string(r->iterations).c_str(), r->reprojectionRmsPx, us,
                r->cameraFromObject.translation().norm(), note.c_str());
    results.push_back(e);
  }
  for (const auto& e : results)
    if (e["ok"].get<bool>()) {
      const auto& t = e["transforms"]["camera_from_object"];
      std::printf("camera_from_object (%s):\n", e["method"].get<std::string>().c_str());
      for (int row = 0; row < 4; ++row)
        std::printf("  % .9f % .9f % .9f % .9f\n", t[row * 4].get<double>(),
                    t[row * 4 + 1].get<double>(), t[row * 4 + 2].get<double>(),
                    t[row * 4 + 3].get<double>());
      break;
    }
  if (!a.json.empty()) {
    nlohmann::json j;
    j["problem"] = "pose";
    j["point_ids"] = ids;
    j["intrinsics"] = {{"fx", intrinsics->fx},
                       {"fy", intrinsics->fy},
                       {"cx", intrinsics->cx},
                       {"cy", intrinsics->cy},
                       {"distortion", intrinsics->distortion}};
    j["results"] = results;
    if (!writeJsonOutput(a.json, j)) return 2;
  }
  if (ok > 0) return 0;
  return invalid == static_cast<int>(methods.size()) ? 2 : 1;
}

}  // namespace

void registerPoseCommand(CLI::App& app, CommandContext& context) {
  auto args = std::make_shared<PoseArgs>();
  CLI::App* cmd = app.add_subcommand(
      "pose", "Camera/object pose from one image: thesis chapter 4 and OpenCV solvePnP");
  cmd->add_option("--model", args->model, "CSV id,X,Y,Z of the model points (object frame, metres)")
      ->required();
  cmd->add_option("--image-points", args->imagePoints, "CSV id,u,v of their images (pixels)")
      ->required();
  cmd->add_option("--intrinsics", args->intrinsics, "fx,fy,cx,cy[,k1,k2,p1,p2[,k3]] in pixels")
      ->required();
  cmd->add_option(
         "--method", args->method,
         "weak-perspective, paraperspective, nonlinear, opencv-iterative, opencv-sqpnp or all")
      ->capture_default_str();
  cmd->add_option("--json", args->json, "write the result JSON here");
  cmd->callback([args, &context] { context.exitCode = runPose(*args); });
}

}  // namespace hew::cli
