// The TCP protocol against the reference server on loopback: conventions, malformed lines,
// a server that drops the connection or dies, timeouts, reconnect.
#include "RobotServerProcess.h"
#include "acquisition/Clock.h"
#include "acquisition/TcpRobot.h"
#include "geometry/Rotation.h"

#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <atomic>
#include <netinet/in.h>
#include <sstream>
#include <sys/socket.h>
#include <thread>

using namespace hew;
using namespace hew::acquisition;

namespace {

geometry::Rigid3 testPose() {
  return {geometry::rotationFromAxisAngle(Eigen::Vector3d(0.2, 0.9, -0.4).normalized(), 1.3),
          Eigen::Vector3d(0.45, -0.08, 0.61)};
}

std::string poseArg(const geometry::Rigid3& t) {
  std::ostringstream s;
  s.precision(17);
  for (double v : t.toRowMajor()) s << v << " ";
  return s.str();
}

std::unique_ptr<TcpRobot> connectTo(const RobotServerProcess& server,
                                    const session::RobotPoseFormat& f = {}) {
  auto r = TcpRobot::connect(server.uri(), f);
  EXPECT_TRUE(r.hasValue()) << r.status().toString();
  return r ? std::move(*r) : nullptr;
}

}  // namespace

TEST(TcpRobot, ReadsThePoseInEveryConvention) {
  const geometry::Rigid3 t = testPose();
  for (const std::string send : {"matrix", "ur", "kuka", "mm-matrix"}) {
    RobotServerProcess server({"--pose", poseArg(t), "--send", send});
    ASSERT_GT(server.port(), 0) << send;
    auto robot = connectTo(server);
    ASSERT_TRUE(robot) << send;
    for (int i = 0; i < 3; ++i) {
      const double before = steadyNowS();
      auto p = robot->currentPose();
      ASSERT_TRUE(p.hasValue()) << send << ": " << p.status().toString();
      EXPECT_LT((p->baseFromGripper.matrix() - t.matrix()).norm(), 1e-9) << send;
      EXPECT_GE(p->stampS, before);
      EXPECT_LE(p->stampS, steadyNowS());
      EXPECT_EQ(p->status, "ok");
      EXPECT_TRUE(p->robotStampS.has_value());
    }
    EXPECT_NE(robot->status().find("connected"), std::string::npos) << robot->status();
  }
}

TEST(TcpRobot, MalformedLineIsAClearErrorAndTheSessionGoesOn) {
  RobotServerProcess server({"--pose", poseArg(testPose()), "--malformed", "2"});
  auto robot = connectTo(server);
  ASSERT_TRUE(robot);
  EXPECT_TRUE(robot->currentPose().hasValue());
  auto bad = robot->currentPose();
  ASSERT_FALSE(bad.hasValue());
  EXPECT_EQ(bad.status().code(), StatusCode::InvalidInput);
  EXPECT_NE(bad.status().message().find("malformed"), std::string::npos) << bad.status().message();
  EXPECT_TRUE(robot->connected());
  auto next = robot->currentPose();
  ASSERT_TRUE(next.hasValue()) << next.status().toString();
  EXPECT_LT((next->baseFromGripper.matrix() - testPose().matrix()).norm(), 1e-9);
  EXPECT_TRUE(robot->currentPose().hasValue());
}

TEST(TcpRobot, ServerDisconnectingMidSessionThenReconnect) {
  RobotServerProcess server({"--pose", poseArg(testPose()), "--drop-after", "2"});
  auto robot = connectTo(server);
  ASSERT_TRUE(robot);
  EXPECT_TRUE(robot->currentPose().hasValue());
  EXPECT_TRUE(robot->currentPose().hasValue());
  auto lost = robot->currentPose();
  ASSERT_FALSE(lost.hasValue());
  EXPECT_EQ(lost.status().code(), StatusCode::IoError);
  EXPECT_NE(lost.status().message().find("disconnected"), std::string::npos)
      << lost.status().message();
  EXPECT_FALSE(robot->connected());
  EXPECT_NE(robot->status().find("disconnected"), std::string::npos) << robot->status();
  auto still = robot->currentPose();  // no crash, the same clear message
  EXPECT_FALSE(still.hasValue());
  ASSERT_TRUE(robot->reconnect().isOk());
  EXPECT_TRUE(robot->connected());
  auto again = robot->currentPose();
  ASSERT_TRUE(again.hasValue()) << again.status().toString();
  EXPECT_LT((again->baseFromGripper.matrix() - testPose().matrix()).norm(), 1e-9);
}

TEST(TcpRobot, ServerDiesAndComesBack) {
  auto server =
      std::make_unique<RobotServerProcess>(std::vector<std::string>{"--pose", poseArg(testPose())});
  const int port = server->port();
  auto robot = connectTo(*server);
  ASSERT_TRUE(robot);
  EXPECT_TRUE(robot->currentPose().hasValue());
  server->stop();
  auto lost = robot->currentPose();
  ASSERT_FALSE(lost.hasValue());
  EXPECT_FALSE(robot->connected());
  const Status refused = robot->reconnect();
  EXPECT_FALSE(refused.isOk());
  EXPECT_NE(refused.message().find("hew_robot_server.py"), std::string::npos) << refused.message();
  server = std::make_unique<RobotServerProcess>(
      std::vector<std::string>{"--pose", poseArg(testPose()), "--no-id"}, port);
  ASSERT_EQ(server->port(), port);
  ASSERT_TRUE(robot->reconnect().isOk());
  auto back = robot->currentPose();
  ASSERT_TRUE(back.hasValue()) << back.status().toString();
}

TEST(TcpRobot, SilentServerTimesOut) {
  const int listener = ::socket(AF_INET, SOCK_STREAM, 0);
  ASSERT_GE(listener, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(::bind(listener, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
  ASSERT_EQ(::listen(listener, 1), 0);
  socklen_t len = sizeof addr;
  ::getsockname(listener, reinterpret_cast<sockaddr*>(&addr), &len);
  TcpRobotOptions o;
  o.replyTimeoutS = 0.3;
  auto robot = TcpRobot::connect("127.0.0.1", ntohs(addr.sin_port), {}, o);
  ASSERT_TRUE(robot.hasValue()) << robot.status().toString();
  const double t0 = steadyNowS();
  auto p = (*robot)->currentPose();
  ASSERT_FALSE(p.hasValue());
  EXPECT_NE(p.status().message().find("did not answer within 0.30 s"), std::string::npos)
      << p.status().message();
  EXPECT_GE(steadyNowS() - t0, 0.29);
  EXPECT_TRUE((*robot)->connected());  // a slow controller is not a lost one
  // The status bar does not wait for a request in flight (its own lock).
  TcpRobotOptions slow;
  slow.replyTimeoutS = 3.0;
  auto waiting = TcpRobot::connect("127.0.0.1", ntohs(addr.sin_port), {}, slow);
  ASSERT_TRUE(waiting.hasValue());
  std::atomic<bool> done{false};
  std::thread request([&] {
    (void)(*waiting)->currentPose();
    done = true;
  });
  ::usleep(100000);
  const std::string line = (*waiting)->status();
  EXPECT_FALSE(done.load());  // answered while the request still waits for its reply
  EXPECT_TRUE((*waiting)->connected());
  EXPECT_NE(line.find("connected"), std::string::npos) << line;
  request.join();
  ::close(listener);
}

TEST(TcpRobot, BadUrisAndClosedPorts) {
  for (const std::string uri : {"tcp://localhost", "tcp://:30555", "tcp://host:0",
                                "tcp://host:99999", "tcp://[::1:5", "udp://x:1"}) {
    auto r = TcpRobot::connect(uri, {});
    EXPECT_FALSE(r.hasValue()) << uri;
    if (!r)
      EXPECT_EQ(r.status().code(), StatusCode::InvalidInput) << uri << ": " << r.status().message();
  }
  // A port nobody listens on (bound, then closed).
  const int s = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(::bind(s, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
  socklen_t len = sizeof addr;
  ::getsockname(s, reinterpret_cast<sockaddr*>(&addr), &len);
  ::close(s);
  auto r = TcpRobot::connect("127.0.0.1", ntohs(addr.sin_port), {});
  ASSERT_FALSE(r.hasValue());
  EXPECT_EQ(r.status().code(), StatusCode::IoError);
  EXPECT_NE(r.status().message().find("cannot connect"), std::string::npos) << r.status().message();
}
