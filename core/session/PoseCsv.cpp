#include "session/PoseCsv.h"

#include "base/NumberParse.h"
#include "geometry/Quaternion.h"
#include "geometry/Rotation.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <set>
#include <sstream>

namespace hew::session {

namespace {

// A line ending in one comma (some spreadsheets write one) reads as the same line without it,
// as in the robot pose reader (RobotPoseFormat.cpp).
std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream s(line);
  while (std::getline(s, field, ',')) {
    const auto b = field.find_first_not_of(" \t\r");
    const auto e = field.find_last_not_of(" \t\r");
    out.push_back(b == std::string::npos ? std::string() : field.substr(b, e - b + 1));
  }
  return out;
}

bool parseNumber(const std::string& s, double* out) { return parseFiniteNumber(s, out); }

// Reads the rows of a CSV with `columns` fields (id + numbers) after a header.
Expected<std::vector<std::pair<std::string, std::vector<double>>>> readNumericCsv(
    const std::string& path, size_t columns, const std::string& what,
    const std::string& expectedHeader) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    return Status::invalidInput(what + ": '" + path + "' is a folder: give the CSV file in it");
  std::ifstream in(path);
  if (!in) return Status::ioError("cannot open " + what + " file '" + path + "'");
  std::string line;
  size_t lineNo = 0;
  bool header = false;
  std::set<std::string> ids;
  std::vector<std::pair<std::string, std::vector<double>>> rows;
  while (std::getline(in, line)) {
    ++lineNo;
    if (line.find_first_not_of(" \t\r") == std::string::npos ||
        line[line.find_first_not_of(" \t")] == '#')
      continue;
    const auto fields = splitCsv(line);
    if (!header) {
      header = true;
      double dummy;
      if (fields.size() > 1 && parseNumber(fields[1], &dummy))
        return Status::invalidInput(what + " file '" + path + "' line " + std::to_string(lineNo) +
                                    ": expected a header line (" + expectedHeader +
                                    ") before the data");
      if (fields.size() != columns)
        return Status::invalidInput(what + " file '" + path + "': the header has " +
                                    std::to_string(fields.size()) + " columns, expected " +
                                    std::to_string(columns) + " (" + expectedHeader + ")");
      continue;
    }
    if (fields.size() != columns)
      return Status::invalidInput(what + " file '" + path + "' line " + std::to_string(lineNo) +
                                  ": " + std::to_string(fields.size()) + " fields, expected " +
                                  std::to_string(columns) + " (" + expectedHeader + ")");
    if (fields[0].empty())
      return Status::invalidInput(what + " file '" + path + "' line " + std::to_string(lineNo) +
                                  ": empty id");
    if (!ids.insert(fields[0]).second)
      return Status::invalidInput(what + " file '" + path + "' line " + std::to_string(lineNo) +
                                  ": id '" + fields[0] + "' appears twice");
    std::vector<double> values(columns - 1);
    for (size_t c = 1; c < columns; ++c)
      if (!parseNumber(fields[c], &values[c - 1]))
        return Status::invalidInput(what + " file '" + path + "' line " + std::to_string(lineNo) +
                                    " column " + std::to_string(c + 1) + ": '" + fields[c] +
                                    "' is not a finite number");
    rows.emplace_back(fields[0], std::move(values));
  }
  if (!header || rows.empty())
    return Status::invalidInput(what + " file '" + path + "' has no data rows");
  return rows;
}

}  // namespace

Expected<std::vector<IdentifiedPose>> readPoseCsv(const std::string& path,
                                                  const std::string& what) {
  auto rows = readNumericCsv(path, 8, what, "id,tx,ty,tz,qx,qy,qz,qw");
  if (!rows) return rows.status();
  std::vector<IdentifiedPose> out;
  size_t row = 0;
  for (const auto& [id, v] : *rows) {
    ++row;
    const geometry::Quat q = geometry::quaternionFromXyzw(v[3], v[4], v[5], v[6]);
    const double norm = q.norm();
    if (std::abs(norm - 1.0) > 1e-3) {
      std::ostringstream s;
      s << what << " file '" << path << "', id " << id << ": the quaternion (qx,qy,qz,qw) has norm "
        << norm
        << ", not 1: check the column order (x y z w) and that the rotation is a quaternion";
      return Status::invalidInput(s.str());
    }
    const Eigen::Vector3d t(v[0], v[1], v[2]);
    if (!(t.stableNorm() <= kMaxTranslationM)) {
      std::ostringstream s;
      s << what << " file '" << path << "', id " << id << ": translation " << t.stableNorm()
        << " m is beyond 1 km: the columns tx,ty,tz are metres (millimetres divided by 1000)";
      return Status::invalidInput(s.str());
    }
    out.push_back({id, geometry::Rigid3(geometry::rotationFromQuaternion(q / norm), t)});
  }
  return out;
}

Expected<std::vector<IdentifiedProjection>> readProjectionCsv(const std::string& path) {
  auto rows = readNumericCsv(path, 13, "projection matrices", "id,m11,...,m34");
  if (!rows) return rows.status();
  std::vector<IdentifiedProjection> out;
  for (const auto& [id, v] : *rows) {
    IdentifiedProjection p;
    p.id = id;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c)
        p.projection(r, c) = v[static_cast<size_t>(r) * 4 + static_cast<size_t>(c)];
    out.push_back(p);
  }
  return out;
}

// writeFileAtomically: AtomicFile.cpp.

std::string poseCsvText(const std::vector<IdentifiedPose>& poses) {
  std::ostringstream s;
  s << "id,tx,ty,tz,qx,qy,qz,qw\n" << std::setprecision(17);
  for (const auto& p : poses) {
    const Eigen::Vector4d q = p.pose.quaternionXyzw();
    const auto& t = p.pose.translation();
    s << p.id << ',' << t.x() << ',' << t.y() << ',' << t.z() << ',' << q(0) << ',' << q(1) << ','
      << q(2) << ',' << q(3) << '\n';
  }
  return s.str();
}

Status writePoseCsv(const std::string& path, const std::vector<IdentifiedPose>& poses) {
  return writeFileAtomically(path, poseCsvText(poses));
}

std::string projectionCsvText(const std::vector<IdentifiedProjection>& projections) {
  std::ostringstream s;
  s << "id,m11,m12,m13,m14,m21,m22,m23,m24,m31,m32,m33,m34\n" << std::setprecision(17);
  for (const auto& p : projections) {
    s << p.id;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) s << ',' << p.projection(r, c);
    s << '\n';
  }
  return s.str();
}

Status writeProjectionCsv(const std::string& path,
                          const std::vector<IdentifiedProjection>& projections) {
  return writeFileAtomically(path, projectionCsvText(projections));
}

}  // namespace hew::session
