#include "session/SessionExport.h"

#include "geometry/Quaternion.h"
#include "geometry/Rotation.h"
#include "session/PoseCsv.h"

#include <nlohmann/json.hpp>
#include <opencv2/core/persistence.hpp>

#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <optional>
#include <regex>
#include <sstream>

namespace hew::session {

Status exportOpenCvYaml(const std::string& path, const std::string& name, const geometry::Rigid3& t,
                        const camera::CameraIntrinsics* c) {
  auto text = openCvYamlText(name, t, c);
  if (!text) return Status::ioError("cannot write " + path + ": " + text.status().message());
  return writeFileAtomically(path, *text);
}

Expected<std::string> openCvYamlText(const std::string& name, const geometry::Rigid3& t,
                                     const camera::CameraIntrinsics* c) {
  try {
    cv::FileStorage fs(
        ".yaml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_YAML);
    if (!fs.isOpened()) return Status::internal("OpenCV cannot open a YAML string");
    cv::Mat m(4, 4, CV_64F);
    const Eigen::Matrix4d e = t.matrix();
    for (int r = 0; r < 4; ++r)
      for (int k = 0; k < 4; ++k) m.at<double>(r, k) = e(r, k);
    fs << name << m;
    if (c) {
      fs << "image_width" << c->width << "image_height" << c->height << "camera_matrix"
         << c->cameraMatrix();
      fs << "distortion_coefficients"
         << (c->distortion.empty() ? cv::Mat::zeros(1, 5, CV_64F) : c->distCoeffs());
    }
    return fs.releaseAndGetString();
  } catch (const std::exception& e) {  // cv::Exception, or std::bad_alloc
    return Status::internal(e.what());
  }
}

Expected<geometry::Rigid3> readOpenCvYamlTransform(const std::string& path,
                                                   const std::string& name) {
  try {
    cv::FileStorage fs(path, cv::FileStorage::READ);
    if (!fs.isOpened()) return Status::ioError("cannot open " + path);
    // The node's size is checked before OpenCV allocates the matrix it declares.
    const cv::FileNode n = fs[name];
    if (!n.isMap() || !n["rows"].isInt() || !n["cols"].isInt() ||
        static_cast<int>(n["rows"]) != 4 || static_cast<int>(n["cols"]) != 4 ||
        !n["data"].isSeq() || n["data"].size() != 16)
      return Status::invalidInput(path + ": no 4x4 matrix '" + name + "'");
    cv::Mat m;
    n >> m;
    if (m.rows != 4 || m.cols != 4)
      return Status::invalidInput(path + ": no 4x4 matrix '" + name + "'");
    m.convertTo(m, CV_64F);
    Eigen::Matrix4d e;
    for (int r = 0; r < 4; ++r)
      for (int k = 0; k < 4; ++k) e(r, k) = m.at<double>(r, k);
    std::string why;
    if (!geometry::isValidRigid(e, 1e-6, &why)) return Status::invalidInput(path + ": " + why);
    return geometry::Rigid3::fromMatrix(e);
  } catch (const std::exception& e) {  // cv::Exception, or std::length_error from its parser
    return Status::invalidInput(path + ": " + e.what());
  }
}

std::string rosStaticTransformLaunch(const geometry::Rigid3& t, const FramePair& f) {
  const Eigen::Vector4d q = t.quaternionXyzw();
  std::ostringstream s;
  s << std::setprecision(12);
  s << "<launch>\n  <!-- " << f.parent << "_from_" << f.child << " (HandEye Workbench) -->\n"
    << "  <node pkg=\"tf2_ros\" type=\"static_transform_publisher\" name=\"" << f.child
    << "_broadcaster\"\n"
    << "        args=\"" << t.translation().x() << ' ' << t.translation().y() << ' '
    << t.translation().z() << ' ' << q.x() << ' ' << q.y() << ' ' << q.z() << ' ' << q.w() << ' '
    << f.parent << ' ' << f.child << "\" />\n</launch>\n";
  return s.str();
}

Expected<geometry::Rigid3> parseRosStaticTransformLaunch(const std::string& text,
                                                         FramePair* frames) {
  std::smatch m;
  if (!std::regex_search(text, m, std::regex(R"re(args\s*=\s*"([^"]*)")re")))
    return Status::invalidInput("no static_transform_publisher args in the launch file");
  std::istringstream s(m[1].str());
  double v[7];
  FramePair f;
  for (double& x : v)
    if (!(s >> x))
      return Status::invalidInput(
          "static_transform_publisher args need x y z qx qy qz qw parent child");
  if (!(s >> f.parent >> f.child))
    return Status::invalidInput("static_transform_publisher args lack the frame names");
  if (frames) *frames = f;
  return geometry::Rigid3::fromTranslationQuaternionXyzw({v[0], v[1], v[2]}, v[3], v[4], v[5],
                                                         v[6]);
}

namespace {

// --x … --qw values and the frames, in the order of static_transform_publisher's help.
std::vector<std::pair<std::string, std::string>> ros2Arguments(const geometry::Rigid3& t,
                                                               const FramePair& f) {
  const Eigen::Vector4d q = t.quaternionXyzw();
  const double v[7] = {
      t.translation().x(), t.translation().y(), t.translation().z(), q.x(), q.y(), q.z(), q.w()};
  const char* keys[7] = {"--x", "--y", "--z", "--qx", "--qy", "--qz", "--qw"};
  std::vector<std::pair<std::string, std::string>> out;
  for (int k = 0; k < 7; ++k) {
    std::ostringstream s;
    s << std::setprecision(12) << v[k];
    out.emplace_back(keys[k], s.str());
  }
  out.emplace_back("--frame-id", f.parent);
  out.emplace_back("--child-frame-id", f.child);
  return out;
}

}  // namespace

std::string ros2StaticTransformLaunch(const geometry::Rigid3& t, const FramePair& f) {
  std::ostringstream s;
  s << "# " << f.parent << "_from_" << f.child << " (HandEye Workbench): the pose of " << f.child
    << " in " << f.parent << ".\n"
    << "# ros2 launch <this file>\n"
    << "from launch import LaunchDescription\n"
    << "from launch_ros.actions import Node\n\n\n"
    << "def generate_launch_description():\n"
    << "    return LaunchDescription([\n"
    << "        Node(\n"
    << "            package='tf2_ros',\n"
    << "            executable='static_transform_publisher',\n"
    << "            name='" << f.child << "_broadcaster',\n"
    << "            arguments=[";
  bool first = true;
  for (const auto& [key, value] : ros2Arguments(t, f)) {
    s << (first ? "" : ",\n                       ") << "'" << key << "', '" << value << "'";
    first = false;
  }
  s << "],\n        ),\n    ])\n";
  return s.str();
}

std::string ros2StaticTransformCommand(const geometry::Rigid3& t, const FramePair& f) {
  std::ostringstream s;
  s << "ros2 run tf2_ros static_transform_publisher";
  for (const auto& [key, value] : ros2Arguments(t, f)) s << ' ' << key << ' ' << value;
  s << "\n";
  return s.str();
}

Expected<geometry::Rigid3> parseRos2StaticTransformArguments(const std::string& text,
                                                             FramePair* frames) {
  // Tokens of the command line or of the launch file's list ('--x', '0.1', …).
  std::vector<std::string> tokens;
  const std::regex token(R"re([^\s,'"\[\]()]+)re");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), token);
       it != std::sregex_iterator(); ++it)
    tokens.push_back(it->str());
  auto valueOf = [&tokens](const std::string& key) -> std::optional<std::string> {
    for (size_t k = 0; k + 1 < tokens.size(); ++k)
      if (tokens[k] == key) return tokens[k + 1];
    return std::nullopt;
  };
  double v[7];
  const char* keys[7] = {"--x", "--y", "--z", "--qx", "--qy", "--qz", "--qw"};
  for (int k = 0; k < 7; ++k) {
    const auto x = valueOf(keys[k]);
    if (!x) return Status::invalidInput(std::string("static_transform_publisher lacks ") + keys[k]);
    char* end = nullptr;
    v[k] = std::strtod(x->c_str(), &end);
    if (end == x->c_str() || *end != '\0' || !std::isfinite(v[k]))
      return Status::invalidInput(std::string(keys[k]) + " '" + *x + "' is not a number");
  }
  FramePair f;
  const auto parent = valueOf("--frame-id"), child = valueOf("--child-frame-id");
  if (!parent || !child)
    return Status::invalidInput("static_transform_publisher lacks --frame-id or --child-frame-id");
  f.parent = *parent;
  f.child = *child;
  if (frames) *frames = f;
  return geometry::Rigid3::fromTranslationQuaternionXyzw({v[0], v[1], v[2]}, v[3], v[4], v[5],
                                                         v[6]);
}

std::string urdfJoint(const geometry::Rigid3& t, const FramePair& f, const std::string& jointName) {
  const auto rpy = geometry::rollPitchYawFromRotation(t.rotation());
  std::ostringstream s;
  s << std::setprecision(12);
  s << "<joint name=\"" << jointName << "\" type=\"fixed\">\n  <parent link=\"" << f.parent
    << "\"/>\n  <child link=\"" << f.child << "\"/>\n  <origin xyz=\"" << t.translation().x() << ' '
    << t.translation().y() << ' ' << t.translation().z() << "\" rpy=\"" << rpy.roll << ' '
    << rpy.pitch << ' ' << rpy.yaw << "\"/>\n</joint>\n";
  return s.str();
}

Expected<geometry::Rigid3> parseUrdfJoint(const std::string& text, FramePair* frames) {
  std::smatch m;
  auto grab = [&](const std::string& re, std::string* out) {
    if (!std::regex_search(text, m, std::regex(re))) return false;
    *out = m[1].str();
    return true;
  };
  std::string xyz, rpy;
  FramePair f;
  if (!grab(R"re(xyz\s*=\s*"([^"]*)")re", &xyz) || !grab(R"re(rpy\s*=\s*"([^"]*)")re", &rpy))
    return Status::invalidInput("URDF joint has no <origin xyz rpy>");
  grab(R"re(<parent\s+link\s*=\s*"([^"]*)")re", &f.parent);
  grab(R"re(<child\s+link\s*=\s*"([^"]*)")re", &f.child);
  std::istringstream a(xyz), b(rpy);
  Eigen::Vector3d t;
  geometry::RollPitchYaw r;
  if (!(a >> t.x() >> t.y() >> t.z()) || !(b >> r.roll >> r.pitch >> r.yaw))
    return Status::invalidInput("URDF origin needs three numbers in xyz and in rpy");
  if (frames) *frames = f;
  return geometry::Rigid3(geometry::rotationFromRollPitchYaw(r), t);
}

Status exportMoveItSamples(const std::string& path, const Session& s) {
  auto text = moveItSamplesText(s);
  if (!text) return text.status();
  return writeFileAtomically(path, *text);
}

Expected<std::string> moveItSamplesText(const Session& s) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& x : s.samples) {
    if (x.state != SampleState::Detected || !x.pose) continue;
    const auto b = x.baseFromGripper.toRowMajor();
    const auto c = x.pose->cameraFromTarget.toRowMajor();
    out.push_back({{"effector_wrt_world", std::vector<double>(b.begin(), b.end())},
                   {"object_wrt_sensor", std::vector<double>(c.begin(), c.end())}});
  }
  if (out.empty())
    return Status::invalidInput(
        "no detected sample with a camera pose to export: run detect or calibrate first");
  return out.dump(1) + "\n";
}

}  // namespace hew::session
