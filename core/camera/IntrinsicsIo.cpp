#include "camera/IntrinsicsIo.h"

#include "base/NumberParse.h"

#include <opencv2/core/persistence.hpp>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

namespace hew::camera {

namespace {

std::string readAll(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

Expected<CameraIntrinsics> finish(CameraIntrinsics c, const std::string& path) {
  std::string why;
  if (!c.check(&why)) return Status::invalidInput(path + ": " + why);
  return c;
}

DistortionModel modelForCount(size_t n) {
  if (n == 0) return DistortionModel::None;
  if (n <= 5) return DistortionModel::RadialTangential;
  return DistortionModel::Rational;
}

// Whether the matrix node `n` holds at most `maxEntries` numbers, checked before OpenCV reads
// it: an `!!opencv-matrix` with a huge rows × cols makes FileStorage allocate it first (a
// fuzzed file asked for 48 GB).
bool smallMatrixNode(const cv::FileNode& n, double maxEntries) {
  if (n.isSeq()) return static_cast<double>(n.size()) <= maxEntries;
  if (!n.isMap()) return false;
  const cv::FileNode rows = n["rows"], cols = n["cols"], data = n["data"];
  if (!rows.isInt() || !cols.isInt() || !data.isSeq()) return false;
  const double count = static_cast<double>(static_cast<int>(rows)) * static_cast<int>(cols);
  return static_cast<int>(rows) > 0 && static_cast<int>(cols) > 0 && count <= maxEntries &&
         static_cast<double>(data.size()) == count;
}

Expected<CameraIntrinsics> loadOpenCv(const std::string& path) {
  CameraIntrinsics c;
  try {
    cv::FileStorage fs(path, cv::FileStorage::READ);
    if (!fs.isOpened()) return Status::ioError("cannot open " + path + " as OpenCV FileStorage");
    cv::Mat k, d;
    for (const char* key : {"camera_matrix", "cameraMatrix", "K", "intrinsics"}) {
      if (!k.empty() || fs[key].empty()) continue;
      if (!smallMatrixNode(fs[key], 9))
        return Status::invalidInput(path + ": '" + key +
                                    "' is not a 3x3 matrix (rows: 3, cols: 3 and 9 numbers)");
      fs[key] >> k;
    }
    for (const char* key :
         {"distortion_coefficients", "dist_coeffs", "distCoeffs", "D", "distortion"}) {
      if (!d.empty() || fs[key].empty()) continue;
      if (!smallMatrixNode(fs[key], 14))
        return Status::invalidInput(path + ": '" + key +
                                    "' is not a list of at most 14 distortion coefficients");
      fs[key] >> d;
    }
    if (k.empty() || k.total() != 9)
      return Status::invalidInput(path +
                                  ": no 3x3 camera_matrix (keys camera_matrix, cameraMatrix or K)");
    k.convertTo(k, CV_64F);
    c.fx = k.at<double>(0, 0);
    c.skew = k.at<double>(0, 1);
    c.cx = k.at<double>(0, 2);
    c.fy = k.at<double>(1, 1);
    c.cy = k.at<double>(1, 2);
    if (!fs["image_width"].empty()) fs["image_width"] >> c.width;
    if (!fs["image_height"].empty()) fs["image_height"] >> c.height;
    std::string model;
    if (!fs["distortion_model"].empty()) fs["distortion_model"] >> model;
    if (!d.empty()) {
      d.convertTo(d, CV_64F);
      d = d.reshape(1, 1);
      for (int i = 0; i < d.cols; ++i) c.distortion.push_back(d.at<double>(0, i));
    }
    auto m = distortionModelFromName(model);
    c.model = m ? *m : modelForCount(c.distortion.size());
    if (c.model == DistortionModel::RadialTangential) c.distortion.resize(5, 0.0);
    if (c.model == DistortionModel::Rational) c.distortion.resize(8, 0.0);
  } catch (const std::exception& e) {
    // cv::Exception, and the std::length_error and std::bad_alloc that OpenCV's parser lets
    // through on some corrupt files (a fuzzed YAML made it ask for a string over max_size()).
    return Status::invalidInput(path + ": not a readable OpenCV FileStorage file (" + e.what() +
                                ")");
  }
  return finish(c, path);
}

Expected<CameraIntrinsics> loadRos(const std::string& path) {
  CameraIntrinsics c;
  try {
    YAML::Node n = YAML::LoadFile(path);
    auto k = n["camera_matrix"]["data"];
    if (!k || k.size() != 9)
      return Status::invalidInput(path +
                                  ": no camera_matrix.data with 9 numbers (ROS camera_info)");
    c.fx = k[0].as<double>();
    c.skew = k[1].as<double>();
    c.cx = k[2].as<double>();
    c.fy = k[4].as<double>();
    c.cy = k[5].as<double>();
    if (n["image_width"]) c.width = n["image_width"].as<int>();
    if (n["image_height"]) c.height = n["image_height"].as<int>();
    if (auto d = n["distortion_coefficients"]["data"])
      for (const auto& v : d) c.distortion.push_back(v.as<double>());
    std::string model = n["distortion_model"] ? n["distortion_model"].as<std::string>() : "";
    auto m = distortionModelFromName(model);
    c.model = m ? *m : modelForCount(c.distortion.size());
    bool allZero = true;
    for (double v : c.distortion) allZero = allZero && v == 0.0;
    if (c.model == DistortionModel::RadialTangential) c.distortion.resize(5, 0.0);
    if (c.model == DistortionModel::Rational) c.distortion.resize(8, 0.0);
    if (allZero && c.model != DistortionModel::Fisheye) {
      c.model = DistortionModel::None;
      c.distortion.clear();
    }
  } catch (const std::exception& e) {  // YAML::Exception, or std::bad_alloc on a corrupt file
    return Status::invalidInput(path + ": not a readable ROS camera_info YAML (" + e.what() + ")");
  }
  return finish(c, path);
}

Expected<CameraIntrinsics> loadVisp(const std::string& path) {
  const std::string text = readAll(path);
  std::string bad;  // the first tag whose text is not a finite number
  auto tag = [&bad](const std::string& s, const std::string& name) -> std::optional<double> {
    std::smatch m;
    if (!std::regex_search(s, m, std::regex("<" + name + ">([^<]*)</" + name + ">")))
      return std::nullopt;
    double v = 0.0;
    if (parseFiniteNumber(m[1], &v)) return v;
    if (bad.empty()) bad = "<" + name + "> '" + std::string(m[1]) + "'";
    return std::nullopt;
  };
  // Take the model with distortion when the file has several.
  std::string model;
  std::regex modelRe("<model>([\\s\\S]*?)</model>");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), modelRe);
       it != std::sregex_iterator(); ++it) {
    const std::string body = (*it)[1];
    if (model.empty() || body.find("WithDistortion") != std::string::npos) model = body;
  }
  if (model.empty()) return Status::invalidInput(path + ": no <model> in the ViSP camera XML");
  CameraIntrinsics c;
  auto px = tag(model, "px"), py = tag(model, "py"), u0 = tag(model, "u0"), v0 = tag(model, "v0");
  if (!bad.empty())
    return Status::invalidInput(path + ": " + bad + " is not a finite number (pixels)");
  if (!px || !py || !u0 || !v0)
    return Status::invalidInput(path + ": ViSP camera model lacks px, py, u0 or v0");
  c.fx = *px;
  c.fy = *py;
  c.cx = *u0;
  c.cy = *v0;
  for (auto [name, out] :
       {std::pair{"image_width", &c.width}, std::pair{"image_height", &c.height}})
    if (auto v = tag(text, name)) {
      if (!(*v >= 0 && *v <= kMaxPixel && *v == std::floor(*v)))
        return Status::invalidInput(path + ": <" + name +
                                    "> must be a whole number of pixels up to 10^6");
      *out = static_cast<int>(*v);
    }
  const double kud = tag(model, "kud").value_or(0.0);
  if (!bad.empty()) return Status::invalidInput(path + ": " + bad + " is not a finite number");
  // ViSP's kud maps undistorted to distorted: u = u0 + px·x·(1 + kud·r²), OpenCV's k1.
  if (kud != 0.0) {
    c.model = DistortionModel::RadialTangential;
    c.distortion = {kud, 0, 0, 0, 0};
  }
  return finish(c, path);
}

}  // namespace

Expected<CameraIntrinsics> loadIntrinsics(const std::string& path, IntrinsicsFormat format) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    return Status::ioError("intrinsics file not found: " + path);
  if (format == IntrinsicsFormat::Auto) {
    const std::string head = readAll(path).substr(0, 4096);
    if (head.rfind("%YAML", 0) == 0 || head.find("<opencv_storage>") != std::string::npos)
      format = IntrinsicsFormat::OpenCv;
    else if (head.find("<camera>") != std::string::npos || head.find("<px>") != std::string::npos)
      format = IntrinsicsFormat::VispXml;
    else if (head.find("camera_matrix") != std::string::npos &&
             head.find("data") != std::string::npos)
      format = IntrinsicsFormat::RosCameraInfo;
    else
      return Status::invalidInput(path + ": not an OpenCV, ROS camera_info or ViSP camera file");
  }
  switch (format) {
    case IntrinsicsFormat::OpenCv:
      return loadOpenCv(path);
    case IntrinsicsFormat::RosCameraInfo:
      return loadRos(path);
    case IntrinsicsFormat::VispXml:
      return loadVisp(path);
    default:
      break;
  }
  return Status::invalidInput("unknown intrinsics format");
}

Status saveIntrinsicsOpenCv(const std::string& path, const CameraIntrinsics& c) {
  try {
    cv::FileStorage fs(path, cv::FileStorage::WRITE);
    if (!fs.isOpened()) return Status::ioError("cannot write " + path);
    fs << "image_width" << c.width << "image_height" << c.height;
    fs << "camera_matrix" << c.cameraMatrix();
    fs << "distortion_model" << distortionModelName(c.model);
    fs << "distortion_coefficients"
       << (c.distortion.empty() ? cv::Mat::zeros(1, 5, CV_64F) : c.distCoeffs());
  } catch (const std::exception& e) {  // cv::Exception, std::bad_alloc
    return Status::ioError("cannot write " + path + ": " + e.what());
  }
  return Status::ok();
}

Status saveRosCameraInfo(const std::string& path, const CameraIntrinsics& c,
                         const std::string& name) {
  YAML::Emitter e;
  e << YAML::BeginMap;
  e << YAML::Key << "image_width" << YAML::Value << c.width;
  e << YAML::Key << "image_height" << YAML::Value << c.height;
  e << YAML::Key << "camera_name" << YAML::Value << name;
  auto matrix = [&](const char* key, int rows, int cols, const std::vector<double>& data) {
    e << YAML::Key << key << YAML::Value << YAML::BeginMap << YAML::Key << "rows" << YAML::Value
      << rows << YAML::Key << "cols" << YAML::Value << cols << YAML::Key << "data" << YAML::Value
      << YAML::Flow << data << YAML::EndMap;
  };
  e.SetDoublePrecision(17);
  matrix("camera_matrix", 3, 3, {c.fx, c.skew, c.cx, 0, c.fy, c.cy, 0, 0, 1});
  const char* model = c.model == DistortionModel::Fisheye    ? "equidistant"
                      : c.model == DistortionModel::Rational ? "rational_polynomial"
                                                             : "plumb_bob";
  e << YAML::Key << "distortion_model" << YAML::Value << model;
  std::vector<double> d = c.distortion;
  if (c.model == DistortionModel::None) d.assign(5, 0.0);
  matrix("distortion_coefficients", 1, static_cast<int>(d.size()), d);
  matrix("rectification_matrix", 3, 3, {1, 0, 0, 0, 1, 0, 0, 0, 1});
  matrix("projection_matrix", 3, 4, {c.fx, c.skew, c.cx, 0, 0, c.fy, c.cy, 0, 0, 0, 1, 0});
  e << YAML::EndMap;
  std::ofstream f(path);
  if (!f) return Status::ioError("cannot write " + path);
  f << e.c_str() << "\n";
  return f ? Status::ok() : Status::ioError("cannot write " + path);
}

}  // namespace hew::camera
