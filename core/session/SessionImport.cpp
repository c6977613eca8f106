#include "session/SessionImport.h"

#include "base/JsonRead.h"
#include "base/NumberParse.h"
#include "camera/IntrinsicsIo.h"
#include "geometry/Rotation.h"
#include "session/AtomicFile.h"
#include "session/PoseCsv.h"
#include "session/SessionJson.h"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <map>
#include <regex>

namespace hew::session {

namespace fs = std::filesystem;

std::string relativeToSession(const std::string& file, const std::string& sessionPath) {
  const fs::path base = fs::absolute(fs::path(sessionPath)).parent_path();
  std::error_code ec;
  fs::path rel = fs::relative(fs::absolute(file), base, ec);
  if (ec || rel.empty()) rel = fs::absolute(file);
  return rel.generic_string();
}

std::string resolveImage(const std::string& image, const std::string& sessionPath) {
  const fs::path p(image);
  if (p.is_absolute()) return p.string();
  return (fs::absolute(fs::path(sessionPath)).parent_path() / p).lexically_normal().string();
}

Expected<std::string> containedImage(const std::string& sampleId, const std::string& image,
                                     const std::string& sessionPath, bool allowOutside) {
  const std::string path = resolveImage(image, sessionPath);
  if (allowOutside) return path;
  std::error_code ec;
  const fs::path folder =
      fs::weakly_canonical(fs::absolute(fs::path(sessionPath)).parent_path(), ec);
  const fs::path real = fs::weakly_canonical(fs::path(path), ec);
  if (ec) return path;
  auto f = folder.begin();
  auto r = real.begin();
  for (; f != folder.end() && r != real.end() && *f == *r; ++f, ++r) {
  }
  if (f == folder.end() && r != real.end()) return path;
  return Status::invalidInput(
      "sample " + sampleId + ": image '" + image + "' lies outside the session folder '" +
      folder.string() + "'" +
      (real.string() != path ? " (it resolves to '" + real.string() + "')" : "") +
      ": copy the image into the session folder and give its relative path, or pass "
      "--allow-outside-images if you trust this session");
}

bool imagesOutsideAllowed(const Session& s) {
  if (!s.notes.is_object()) return false;
  const auto it = s.notes.find(kAllowOutsideImagesNote);
  return it != s.notes.end() && it->is_boolean() && it->get<bool>();
}

namespace {

// An import whose images lie outside the session's folder (import visp DIR -o elsewhere) is
// the user's explicit choice of those images: it is recorded in the session.
void markImagesOutside(Session& s, const std::string& sessionPath) {
  for (const auto& x : s.samples)
    if (!x.image.empty() && !containedImage(x.id, x.image, sessionPath, false)) {
      if (!s.notes.is_object()) s.notes = nlohmann::json::object();
      s.notes[kAllowOutsideImagesNote] = true;
      return;
    }
}

// A pose holds 6 or 16 numbers. YAML aliases make a node graph that a recursive walk
// expands: a 0.5 KB file of nested aliases is 10⁹ numbers (review D5). The walk stops beyond
// kMaxYamlNumbers numbers or kMaxYamlDepth levels.
constexpr size_t kMaxYamlNumbers = 64;
constexpr int kMaxYamlDepth = 8;

void yamlNumbersInto(const YAML::Node& n, int depth, std::vector<double>& out) {
  if (depth > kMaxYamlDepth || out.size() > kMaxYamlNumbers)
    throw YAML::Exception(n.Mark(), "more than " + std::to_string(kMaxYamlNumbers) +
                                        " numbers or nested deeper than " +
                                        std::to_string(kMaxYamlDepth) +
                                        " levels (YAML aliases expanded): not a pose");
  if (n.IsScalar()) {
    double v = 0.0;
    if (!parseFiniteNumber(n.Scalar(), &v))
      throw YAML::Exception(n.Mark(), "'" + n.Scalar() + "' is not a finite number");
    out.push_back(v);
  } else if (n.IsSequence()) {
    for (const auto& c : n) yamlNumbersInto(c, depth + 1, out);
  }
}

std::vector<double> yamlNumbers(const YAML::Node& n) {
  std::vector<double> out;
  yamlNumbersInto(n, 0, out);
  return out;
}

Expected<geometry::Rigid3> matrixFromNumbers(const std::vector<double>& v,
                                             const std::string& what) {
  if (v.size() != 16)
    return Status::invalidInput(what + ": expected a 4x4 matrix (16 numbers), got " +
                                std::to_string(v.size()));
  Eigen::Matrix4d m;
  for (int k = 0; k < 16; ++k) m(k / 4, k % 4) = v[k];
  if (!(m.topRightCorner<3, 1>().stableNorm() <= kMaxTranslationM))
    return Status::invalidInput(what + ": translation beyond 1 km: the matrices are in metres");
  std::string why;
  if (!geometry::isValidRigid(m, 1e-4, &why)) return Status::invalidInput(what + ": " + why);
  geometry::Rigid3 t = geometry::Rigid3::fromMatrix(m);
  t.rotation() = geometry::projectToRotation(t.rotation());
  return t;
}

}  // namespace

Expected<Session> importVispFolder(const std::string& dir, const std::string& sessionPath,
                                   handeye::Setup setup, const targets::TargetSpec& target) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return Status::ioError("ViSP folder not found: " + dir);
  std::string why;
  if (!target.check(&why)) return Status::invalidInput("target: " + why);
  const std::regex poseRe(R"(^(.*)pose_rPe_(\d+)\.yaml$)"),
      imageRe(R"(^(.*)image[-_](\d+)\.(png|jpg|jpeg|bmp|pgm)$)", std::regex::icase);
  std::map<int, fs::path> poses, images;
  std::vector<fs::path> xmls;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    std::smatch m;
    const bool pose = std::regex_match(name, m, poseRe);
    if (pose || std::regex_match(name, m, imageRe)) {
      long long n = 0;
      if (!parseWholeNumber(m[2], 0, 999999999, &n))
        return Status::invalidInput("ViSP file " + e.path().string() +
                                    ": the number in its name is beyond 999999999: rename it");
      (pose ? poses : images)[static_cast<int>(n)] = e.path();
    } else if (e.path().extension() == ".xml") {
      xmls.push_back(e.path());
    }
  }
  if (poses.empty()) return Status::invalidInput("no ViSP pose files (*pose_rPe_N.yaml) in " + dir);
  Session s;
  s.setup = setup;
  s.target = target;
  std::sort(xmls.begin(), xmls.end());
  Status xmlError;  // a camera XML that is there but cannot be read is not skipped silently
  for (const auto& x : xmls) {
    auto c = camera::loadIntrinsics(x.string(), camera::IntrinsicsFormat::VispXml);
    if (c) {
      s.camera = CameraInfo{*c, "file:" + relativeToSession(x.string(), sessionPath), 0.0};
      break;
    }
    if (xmlError.isOk()) xmlError = c.status();
  }
  if (!s.camera && !xmlError.isOk())
    return Status::invalidInput(xmlError.message() +
                                " (the ViSP camera XML of the folder: fix it or move it away)");
  for (const auto& [n, path] : poses) {
    Sample x;
    x.id = std::to_string(n);
    try {
      YAML::Node y = YAML::LoadFile(path.string());
      const auto v = yamlNumbers(y["data"]);
      if (v.size() != 6)
        return Status::invalidInput(path.string() +
                                    ": expected data with 6 numbers [tx ty tz θux θuy θuz], got " +
                                    std::to_string(v.size()));
      for (double d : v)
        if (!std::isfinite(d))
          return Status::invalidInput(path.string() + ": data holds a non-finite number");
      if (!(Eigen::Vector3d(v[0], v[1], v[2]).stableNorm() <= kMaxTranslationM))
        return Status::invalidInput(path.string() +
                                    ": translation beyond 1 km: the file's t is in metres");
      // rPe: robot base from end-effector, translation in metres and θu in radians.
      x.baseFromGripper = geometry::Rigid3(geometry::rotationFromRotationVector({v[3], v[4], v[5]}),
                                           {v[0], v[1], v[2]});
    } catch (const std::exception& e) {  // YAML::Exception, or std::bad_alloc on a corrupt file
      return Status::invalidInput("cannot read ViSP pose file " + path.string() + ": " + e.what());
    }
    auto img = images.find(n);
    if (img != images.end()) {
      x.image = relativeToSession(img->second.string(), sessionPath);
    } else {
      x.state = SampleState::Rejected;
      x.reason = "no image for pose " + std::to_string(n);
    }
    s.samples.push_back(std::move(x));
  }
  markImagesOutside(s, sessionPath);
  return s;
}

Expected<Session> importCsv(const CsvImport& in, const std::string& sessionPath) {
  auto robot = readPoseCsv(in.robotPoses, "robot poses (base_from_gripper)");
  if (!robot) return robot.status();
  std::map<std::string, geometry::Rigid3> cameraById;
  if (!in.cameraPoses.empty()) {
    auto cam = readPoseCsv(in.cameraPoses, "camera poses (camera_from_target)");
    if (!cam) return cam.status();
    for (const auto& c : *cam) cameraById[c.id] = c.pose;
  }
  if (in.target) {
    std::string why;
    if (!in.target->check(&why)) return Status::invalidInput("target: " + why);
  }
  Session s;
  s.setup = in.setup;
  s.target = in.target;
  for (const auto& r : *robot) {
    Sample x;
    x.id = r.id;
    x.baseFromGripper = r.pose;
    if (!in.imagesDir.empty()) {
      for (const char* ext : {".png", ".jpg", ".jpeg", ".bmp", ".PNG", ".JPG"}) {
        const fs::path p = fs::path(in.imagesDir) / (r.id + ext);
        std::error_code ec;
        if (fs::exists(p, ec)) {
          x.image = relativeToSession(p.string(), sessionPath);
          break;
        }
      }
    }
    auto c = cameraById.find(r.id);
    if (c != cameraById.end()) {
      SamplePose p;
      p.cameraFromTarget = c->second;
      p.source = "given";
      x.pose = p;
      x.state = SampleState::Detected;
    } else if (!in.cameraPoses.empty() && x.image.empty()) {
      x.state = SampleState::Rejected;
      x.reason = "no camera pose with this id in " + in.cameraPoses;
    }
    s.samples.push_back(std::move(x));
  }
  markImagesOutside(s, sessionPath);
  return s;
}

Expected<Session> importMoveItSamples(const std::string& path, handeye::Setup setup) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    return Status::ioError("MoveIt samples file not found: " + path);
  Session s;
  s.setup = setup;
  try {
    // JSON is YAML, but yaml-cpp recurses: a JSON file goes through the depth-limited reader
    // first (a document nested beyond the limit is refused before yaml-cpp sees it).
    if (fs::path(path).extension() == ".json") {
      auto j = readJsonFile(path, "MoveIt samples file '" + path + "'");
      if (!j) return j.status();
    }
    YAML::Node y = YAML::LoadFile(path);
    if (y.IsMap() && y["samples"]) y = y["samples"];
    if (!y.IsSequence()) return Status::invalidInput(path + ": expected a list of pose samples");
    int k = 0;
    for (const auto& e : y) {
      ++k;
      if (!e["effector_wrt_world"] || !e["object_wrt_sensor"])
        return Status::invalidInput(path + ": sample " + std::to_string(k) +
                                    " lacks effector_wrt_world or object_wrt_sensor");
      auto b = matrixFromNumbers(yamlNumbers(e["effector_wrt_world"]),
                                 "sample " + std::to_string(k) + " effector_wrt_world");
      if (!b) return Status::invalidInput(path + ": " + b.status().message());
      auto c = matrixFromNumbers(yamlNumbers(e["object_wrt_sensor"]),
                                 "sample " + std::to_string(k) + " object_wrt_sensor");
      if (!c) return Status::invalidInput(path + ": " + c.status().message());
      Sample x;
      x.id = std::to_string(k);
      x.baseFromGripper = *b;
      SamplePose p;
      p.cameraFromTarget = *c;
      p.source = "given";
      x.pose = p;
      x.state = SampleState::Detected;
      s.samples.push_back(std::move(x));
    }
  } catch (const std::exception& e) {  // YAML::Exception, or std::bad_alloc on a corrupt file
    return Status::invalidInput("cannot read MoveIt samples " + path + ": " + e.what());
  }
  if (s.samples.empty()) return Status::invalidInput(path + ": no samples");
  return s;
}

Expected<OpenedSession> openSession(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec)) return Status::ioError("no such file or folder: " + path);
  OpenedSession out;
  const fs::path p(path);
  if (fs::is_directory(p, ec)) {
    out.title = fs::absolute(p).filename().string();
    if (out.title.empty()) out.title = fs::absolute(p).parent_path().filename().string();
    const fs::path file = p / "session.json";
    if (fs::is_regular_file(file, ec)) {
      out.file = file.string();
    } else if (fs::is_regular_file(p / "robot_poses.csv", ec) &&
               fs::is_regular_file(p / "camera_poses.csv", ec)) {
      CsvImport in;
      in.robotPoses = (p / "robot_poses.csv").string();
      in.cameraPoses = (p / "camera_poses.csv").string();
      auto s = importCsv(in, file.string());
      if (!s) return s.status();
      out.session = std::move(*s);
      out.file = file.string();
      out.imported = true;
      return out;
    } else {
      return Status::invalidInput(
          "the folder " + path +
          " holds neither a session.json nor robot_poses.csv and camera_poses.csv: give a "
          "session file, or import pose files (handeye-workbench import)");
    }
  } else {
    out.file = path;
    out.title = fs::absolute(p).parent_path().filename().string();
  }
  auto s = loadSession(out.file);
  if (!s) return s.status();
  out.session = std::move(*s);
  // Temporaries of a save that was killed (skipped while another process saves it).
  removeStaleTemporaries(out.file);
  return out;
}

}  // namespace hew::session
