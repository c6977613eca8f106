// Review D14: the reference robot server (resources/robot-server/hew_robot_server.py) could be
// exhausted by any client that reached it: an unbounded request line and a thread per
// connection. These tests speak raw TCP to it, as a hostile client would.
#include "RobotServerProcess.h"
#include "acquisition/Clock.h"
#include "acquisition/TcpRobot.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <string>
#include <sys/socket.h>
#include <vector>

using namespace hew;
using namespace hew::acquisition;

namespace {

constexpr int kMaxLine = 64 * 1024;  // the server's MAX_LINE
constexpr int kMaxConnections = 16;  // the server's MAX_CONNECTIONS

int dialLoopback(int port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return -1;
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  addr.sin_port = htons(static_cast<uint16_t>(port));
  if (::connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
    ::close(fd);
    return -1;
  }
  return fd;
}

bool sendAll(int fd, const std::string& bytes) {
  size_t sent = 0;
  while (sent < bytes.size()) {
    const ssize_t n = ::send(fd, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
    if (n <= 0) return false;
    sent += static_cast<size_t>(n);
  }
  return true;
}

// What the server sends until its first newline, or until it closes the connection or stays
// silent for `timeoutS`. `closed` tells whether it closed the connection after that.
struct Reply {
  std::string line;
  bool closed = false;
};

Reply readReply(int fd, double timeoutS) {
  Reply r;
  const double end = steadyNowS() + timeoutS;
  for (;;) {
    pollfd p{fd, POLLIN, 0};
    const int waitMs = static_cast<int>(std::max(0.0, end - steadyNowS()) * 1000);
    if (::poll(&p, 1, waitMs) <= 0) return r;
    char c = 0;
    const ssize_t n = ::recv(fd, &c, 1, 0);
    if (n <= 0) {
      r.closed = true;
      return r;
    }
    if (c == '\n') return r;
    r.line += c;
  }
}

bool closedWithin(int fd, double timeoutS) {
  const double end = steadyNowS() + timeoutS;
  while (steadyNowS() < end) {
    Reply r = readReply(fd, end - steadyNowS());
    if (r.closed) return true;
  }
  return false;
}

}  // namespace

TEST(RobotServerLimits, AnOverlongRequestLineIsRefusedAndItsConnectionClosed) {
  RobotServerProcess server({});
  ASSERT_GT(server.port(), 0);
  const int fd = dialLoopback(server.port());
  ASSERT_GE(fd, 0);
  // One byte more than a line may hold, and no newline: the server used to buffer without end.
  ASSERT_TRUE(sendAll(fd, std::string(kMaxLine + 1, 'x')));
  const Reply r = readReply(fd, 10.0);
  EXPECT_NE(r.line.find("request longer than 65536 bytes"), std::string::npos) << r.line;
  EXPECT_TRUE(closedWithin(fd, 10.0));
  ::close(fd);
  // The server goes on serving others.
  auto robot = TcpRobot::connect(server.uri(), {});
  ASSERT_TRUE(robot.hasValue()) << robot.status().toString();
  EXPECT_TRUE((*robot)->currentPose().hasValue());
}

TEST(RobotServerLimits, ConnectionsBeyondTheLimitAreRefusedAtOnceAndSlotsComeBack) {
  RobotServerProcess server({});
  ASSERT_GT(server.port(), 0);
  std::vector<int> held;
  for (int i = 0; i < kMaxConnections; ++i) {
    const int fd = dialLoopback(server.port());
    ASSERT_GE(fd, 0) << i;
    // Each connection is answered, so it holds one of the server's threads.
    ASSERT_TRUE(sendAll(fd, "{\"get\":\"status\",\"id\":1}\n"));
    const Reply r = readReply(fd, 10.0);
    ASSERT_NE(r.line.find("\"status\""), std::string::npos) << i << ": " << r.line;
    held.push_back(fd);
  }
  const int extra = dialLoopback(server.port());
  ASSERT_GE(extra, 0);
  const Reply refused = readReply(extra, 10.0);
  EXPECT_NE(refused.line.find("too many connections"), std::string::npos) << refused.line;
  EXPECT_TRUE(closedWithin(extra, 10.0));
  ::close(extra);
  // Hanging up frees a slot: a workbench can connect again (within a few poll intervals).
  ::close(held.back());
  held.pop_back();
  bool served = false;
  for (int attempt = 0; attempt < 50 && !served; ++attempt) {
    auto robot = TcpRobot::connect(server.uri(), {});
    served = robot.hasValue() && (*robot)->currentPose().hasValue();
    if (!served) ::usleep(100000);
  }
  EXPECT_TRUE(served);
  for (int fd : held) ::close(fd);
}
