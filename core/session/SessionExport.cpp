#include "session/SessionExport.h"

#include "geometry/Quaternion.h"
#include "geometry/Rotation.h"
#include "session/PoseCsv.h"

#include <nlohmann/json.hpp>
#include <opencv2/core/persistence.hpp>

#include <iomanip>
#include <regex>
#include <sstream>

namespace hew::session {

Status exportOpenCvYaml(const std::string& path, const std::string& name, const geometry::Rigid3& t,
                        const camera::CameraIntrinsics* c) {
  try {
    cv::FileStorage fs(path, cv::FileStorage::WRITE | cv::FileStorage::FORMAT_YAML);
    if (!fs.isOpened()) return Status::ioError("cannot write " + path);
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
  } catch (const std::exception& e) {  // cv::Exception, or std::bad_alloc
    return Status::ioError("cannot write " + path + ": " + e.what());
  }
  return Status::ok();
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
  return writeFileAtomically(path, out.dump(1) + "\n");
}

}  // namespace hew::session
