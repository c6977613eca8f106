// The readers under hostile input (tests/corpus holds the end-to-end cases): JSON depth and size
// limits before any copy, wrong-typed fields as typed errors, numbers validated at input
// (subnormals accepted, 1 km bound), unknown fields kept on save.
#include "base/JsonRead.h"
#include "base/NumberParse.h"
#include "camera/ProjectionMatrix.h"
#include "session/PoseCsv.h"
#include "session/SessionJson.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

namespace fs = std::filesystem;
using namespace hew;
using nlohmann::json;

namespace {

fs::path tempFile(const std::string& name, const std::string& content) {
  const fs::path dir = fs::temp_directory_path() / "hew_reader_limits_test";
  fs::create_directories(dir);
  std::ofstream(dir / name, std::ios::binary) << content;
  return dir / name;
}

const char* kHead =
    R"({"format":"handeye-workbench-session","schema_version":3,"samples":[],"notes":)";

TEST(JsonRead, DeepNestingIsRefusedWithItsPlace) {
  const std::string deep =
      std::string(kHead) + std::string(1000000, '[') + std::string(1000000, ']') + "}";
  const auto s = session::loadSession(tempFile("deep.json", deep).string());
  ASSERT_FALSE(s);
  EXPECT_NE(s.status().message().find("nested deeper than 64"), std::string::npos);
  EXPECT_NE(s.status().message().find("line 1, column"), std::string::npos);
  // Strings and escapes do not count.
  EXPECT_TRUE(parseJsonText(R"({"a":"[[[[\"[[[[","b":[[1]]})", "x", JsonLimits{3, 10}));
  EXPECT_FALSE(parseJsonText("[[[[1]]]]", "x", JsonLimits{3, 10}));
}

TEST(JsonRead, LongListsAreRefused) {
  EXPECT_TRUE(parseJsonText("[1,2,3]", "x", JsonLimits{8, 3}));
  const auto r = parseJsonText("[1,2,3,4]", "x", JsonLimits{8, 3});
  ASSERT_FALSE(r);
  EXPECT_NE(r.status().message().find("more than 3 entries"), std::string::npos);
}

TEST(JsonRead, NonFiniteOutputIsNamed) {
  json j = {{"results", {{{"residuals", {{"translation_m_mean", INFINITY}}}}}}};
  const Status st = checkJsonFinite(j, "out.json");
  ASSERT_FALSE(st);
  EXPECT_NE(st.message().find("results[0].residuals.translation_m_mean"), std::string::npos);
  EXPECT_TRUE(checkJsonFinite(json{{"a", 1.0}, {"b", nullptr}}, "x"));
}

TEST(NumberParse, SubnormalsAreNumbersOverflowIsNot) {
  double v = 1;
  EXPECT_TRUE(parseFiniteNumber("1e-320", &v));
  EXPECT_GT(v, 0.0);
  EXPECT_TRUE(parseFiniteNumber(" -4.9e-324 ", &v));
  for (const char* bad : {"", "1e999", "-1e999", "nan", "inf", "1x", "--"})
    EXPECT_FALSE(parseFiniteNumber(bad, &v)) << bad;
  long long n = 0;
  EXPECT_FALSE(parseWholeNumber("99999999999999999999", 0, 999999999, &n));
  EXPECT_TRUE(parseWholeNumber("12", 0, 999, &n));
  EXPECT_EQ(n, 12);
}

TEST(SessionJson, WrongTypedFieldsAreTypedErrors) {
  for (const char* text :
       {R"({"format":5,"schema_version":1})", R"({"schema_version":"1"})",
        R"({"schema_version":-3})",
        R"({"schema_version":1,"notes":{"workbench":{"max_rotation_residual_deg":"x"}}})",
        R"({"schema_version":2,"settings":{"max_translation_residual_mm":"2"}})",
        R"({"schema_version":3,"samples":{}})", R"({"schema_version":3,"samples":[{"id":"a"}]})",
        R"({"samples":[{"id":"a","robot_pose":[0,0,0,0,0,0,5]}]})",
        R"({"samples":[{"id":"a","robot_pose":["0",0,0,0,0,0,1]}]})"}) {
    Expected<session::Session> s = Status::internal("not run");
    EXPECT_NO_THROW(s = session::sessionFromJson(json::parse(text))) << text;
    EXPECT_FALSE(s) << text;
    EXPECT_EQ(s.status().message().find("json.exception"), std::string::npos)
        << s.status().message();
  }
}

// A fuzzed session (tests/fuzz/regressions/fuzz_session_json/) had "rows": 9.6e83: read with
// get<int>() that is a float-to-int cast out of range, undefined behaviour (UBSan's report).
TEST(SessionJson, IntegerFieldsMustBeWholeNumbersInRange) {
  const std::string head =
      R"({"format":"handeye-workbench-session","schema_version":3,"samples":[],"target":)";
  auto read = [&](const std::string& target) {
    Expected<session::Session> s = Status::internal("not run");
    EXPECT_NO_THROW(s = session::sessionFromJson(json::parse(head + target + "}"))) << target;
    return s;
  };
  for (
      const char* bad :
      {R"({"type":"chessboard","rows":9.6e83,"cols":6,"square_m":0.02})",
       R"({"type":"chessboard","rows":6.5,"cols":6,"square_m":0.02})",
       R"({"type":"chessboard","rows":-9,"cols":6,"square_m":0.02})",
       R"({"type":"chessboard","rows":9,"cols":18446744073709551615,"square_m":0.02})",
       R"({"type":"aruco","rows":4,"cols":5,"square_m":0.04,"marker_m":0.03,"spacing":0.01,"dictionary":"DICT_4X4_50","first_id":1e300})"}) {
    const auto s = read(bad);
    ASSERT_FALSE(s) << bad;
    EXPECT_NE(s.status().message().find("must be a whole number"), std::string::npos)
        << s.status().message();
  }
  const auto ok = read(R"({"type":"chessboard","rows":9.0,"cols":6,"square_m":0.02})");
  ASSERT_TRUE(ok) << ok.status().message();
  ASSERT_TRUE(ok->target);
  EXPECT_EQ(ok->target->rows, 9);
}

TEST(SessionJson, UnknownFieldsSurviveASave) {
  json j = {{"format", "handeye-workbench-session"},
            {"schema_version", 3},
            {"my_field", {{"a", 1}}},
            {"samples",
             {{{"id", "s1"},
               {"base_from_gripper", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}},
               {"vendor_tag", "A17"}}}}};
  auto s = session::sessionFromJson(j);
  ASSERT_TRUE(s) << s.status().message();
  const json out = session::sessionToJson(*s);
  EXPECT_EQ(out.at("my_field"), j["my_field"]);
  EXPECT_EQ(out.at("samples").at(0).at("vendor_tag"), "A17");
  auto again = session::sessionFromJson(out);
  ASSERT_TRUE(again);
  EXPECT_EQ(session::sessionToJson(*again), out);
}

TEST(PoseCsv, RangesSubnormalsAndTrailingCommas) {
  const std::string head = "id,tx,ty,tz,qx,qy,qz,qw\n";
  EXPECT_TRUE(
      session::readPoseCsv(tempFile("sub.csv", head + "a,1e-320,0,0,0,0,0,1\n").string(), "x"));
  EXPECT_TRUE(session::readPoseCsv(
      tempFile("tc.csv", head.substr(0, head.size() - 1) + ",\na,0,0,0,0,0,0,1,\n").string(), "x"));
  const auto far =
      session::readPoseCsv(tempFile("far.csv", head + "a,1e300,0,0,0,0,0,1\n").string(), "x");
  ASSERT_FALSE(far);
  EXPECT_NE(far.status().message().find("translation 1e+300 m is beyond 1 km"), std::string::npos);
}

TEST(ProjectionMatrix, AnyScaleIsNotSingular) {
  const Eigen::Matrix3d k = (Eigen::Matrix3d() << 600, 0, 320, 0, 600, 240, 0, 0, 1).finished();
  const geometry::Rigid3 pose(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.1, 0.0, 0.5));
  for (double scale : {1.0, 1e300, 1e-300}) {
    const auto d = camera::decomposeProjection(camera::projectionFromPose(k, pose) * scale);
    ASSERT_TRUE(d) << scale << ": " << d.status().message();
    EXPECT_NEAR(d->K(0, 0), 600.0, 1e-6) << scale;
    EXPECT_NEAR(d->cameraFromWorld.translation().x(), 0.1, 1e-9) << scale;
  }
}

}  // namespace
