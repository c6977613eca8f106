#include "acquisition/TcpRobot.h"

#include "acquisition/Clock.h"
#include "acquisition/RobotReply.h"

#include <algorithm>
#include <arpa/inet.h>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

namespace hew::acquisition {

namespace {
constexpr size_t kMaxLine = size_t{64} * 1024;

// The message of an errno value through strerror_r (GNU: returns the text), not strerror,
// whose buffer other threads may overwrite: TcpRobot runs on the acquisition thread.
std::string errnoText(int e) {
  char buffer[256];
  return ::strerror_r(e, buffer, sizeof buffer);
}

std::string seconds(double s) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", s);
  return b;
}
}  // namespace

bool TcpRobotOptions::check(std::string* why) const {
  if (!(connectTimeoutS > 0 && connectTimeoutS < 600 && replyTimeoutS > 0 && replyTimeoutS < 600)) {
    if (why) *why = "TCP timeouts must be in (0, 600) s";
    return false;
  }
  return true;
}

Expected<std::unique_ptr<TcpRobot>> TcpRobot::connect(const std::string& host, int port,
                                                      const session::RobotPoseFormat& format,
                                                      const TcpRobotOptions& options) {
  std::string why;
  if (!options.check(&why)) return Status::invalidInput(why);
  if (host.empty()) return Status::invalidInput("robot URI needs a host: tcp://HOST:PORT");
  if (port <= 0 || port > 65535) return Status::invalidInput("robot port must be 1..65535");
  std::unique_ptr<TcpRobot> r(new TcpRobot());
  r->host_ = host;
  r->port_ = port;
  r->format_ = format;
  r->options_ = options;
  if (Status st = r->openSocket(); !st) return st;
  return r;
}

Expected<std::unique_ptr<TcpRobot>> TcpRobot::connect(const std::string& uri,
                                                      const session::RobotPoseFormat& format,
                                                      const TcpRobotOptions& options) {
  const std::string prefix = "tcp://";
  if (uri.rfind(prefix, 0) != 0)
    return Status::invalidInput("robot URI '" + uri + "' must start with tcp://");
  std::string rest = uri.substr(prefix.size());
  while (!rest.empty() && rest.back() == '/') rest.pop_back();
  std::string host, port;
  if (!rest.empty() && rest[0] == '[') {
    const size_t close = rest.find(']');
    if (close == std::string::npos || close + 1 >= rest.size() || rest[close + 1] != ':')
      return Status::invalidInput("robot URI '" + uri + "': write IPv6 hosts as tcp://[::1]:PORT");
    host = rest.substr(1, close - 1);
    port = rest.substr(close + 2);
  } else {
    const size_t colon = rest.rfind(':');
    if (colon == std::string::npos)
      return Status::invalidInput("robot URI '" + uri + "' needs a port: tcp://HOST:PORT");
    host = rest.substr(0, colon);
    port = rest.substr(colon + 1);
  }
  char* end = nullptr;
  const long p = std::strtol(port.c_str(), &end, 10);
  if (port.empty() || *end != 0 || p <= 0 || p > 65535)
    return Status::invalidInput("robot URI '" + uri + "': the port must be 1..65535");
  return connect(host, static_cast<int>(p), format, options);
}

TcpRobot::~TcpRobot() {
  if (fd_ >= 0) ::close(fd_);
}

std::string TcpRobot::uri() const {
  const bool v6 = host_.find(':') != std::string::npos;
  return "tcp://" + (v6 ? "[" + host_ + "]" : host_) + ":" + std::to_string(port_);
}

Status TcpRobot::openSocket() {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* res = nullptr;
  const int gai = ::getaddrinfo(host_.c_str(), std::to_string(port_).c_str(), &hints, &res);
  if (gai != 0) {
    const std::string why = std::string("cannot resolve '") + host_ + "': " + gai_strerror(gai);
    setError(why);
    return Status::ioError("robot server " + uri() + ": " + why);
  }
  std::string err = "no address";
  for (addrinfo* a = res; a; a = a->ai_next) {
    const int fd = ::socket(a->ai_family, a->ai_socktype | SOCK_CLOEXEC, a->ai_protocol);
    if (fd < 0) {
      err = errnoText(errno);
      continue;
    }
    ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);
    int rc = ::connect(fd, a->ai_addr, a->ai_addrlen);
    if (rc < 0 && errno == EINPROGRESS) {
      pollfd p{fd, POLLOUT, 0};
      rc = ::poll(&p, 1, static_cast<int>(options_.connectTimeoutS * 1000));
      if (rc == 0) {
        err = "no answer within " + seconds(options_.connectTimeoutS) +
              " s (firewall? wrong address?)";
        ::close(fd);
        continue;
      }
      int so = 0;
      socklen_t len = sizeof so;
      ::getsockopt(fd, SOL_SOCKET, SO_ERROR, &so, &len);
      rc = so == 0 ? 0 : -1;
      errno = so;
    }
    if (rc < 0) {
      err = errnoText(errno);
      ::close(fd);
      continue;
    }
    int one = 1;
    ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    fd_ = fd;
    break;
  }
  ::freeaddrinfo(res);
  if (fd_ < 0) {
    setError("cannot connect: " + err);
    return Status::ioError(
        "robot server " + uri() + ": " + ("cannot connect: " + err) +
        ". Is the robot-side server running (resources/robot-server/hew_robot_server.py)?");
  }
  buffer_.clear();
  setError("");
  open_ = true;
  return Status::ok();
}

void TcpRobot::closeSocket(const std::string& why) {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  open_ = false;
  buffer_.clear();
  setError(why);
}

Expected<std::string> TcpRobot::readLine(double deadlineS) {
  for (;;) {
    const size_t nl = buffer_.find('\n');
    if (nl != std::string::npos) {
      std::string line = buffer_.substr(0, nl);
      buffer_.erase(0, nl + 1);
      if (!line.empty() && line.back() == '\r') line.pop_back();
      return line;
    }
    if (buffer_.size() > kMaxLine) {
      buffer_.clear();
      return Status::invalidInput(
          "robot server sent a line longer than 64 KiB without a newline (dropped)");
    }
    const double left = deadlineS - steadyNowS();
    if (left <= 0) return Status::cancelled("timeout");
    pollfd p{fd_, POLLIN, 0};
    const int rc = ::poll(&p, 1, std::max(1, static_cast<int>(std::ceil(left * 1000))));
    if (rc < 0 && errno == EINTR) continue;
    if (rc == 0) return Status::cancelled("timeout");
    char chunk[4096];
    const ssize_t n = ::recv(fd_, chunk, sizeof chunk, 0);
    if (n > 0) {
      buffer_.append(chunk, static_cast<size_t>(n));
      continue;
    }
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR)) continue;
    return Status::ioError(n == 0 ? "the server closed the connection"
                                  : std::string("receive failed: ") + errnoText(errno));
  }
}

Expected<RobotPose> TcpRobot::currentPose() {
  std::lock_guard<std::mutex> g(mutex_);
  if (fd_ < 0)
    return Status::ioError("robot server " + uri() + " is disconnected (" + error() +
                           "): reconnect when it runs again");
  const uint64_t id = ++nextId_;
  const std::string request = poseRequestLine(id);
  const double t0 = steadyNowS();
  const double deadline = t0 + options_.replyTimeoutS;
  size_t sent = 0;
  while (sent < request.size()) {
    const ssize_t n = ::send(fd_, request.data() + sent, request.size() - sent, MSG_NOSIGNAL);
    if (n > 0) {
      sent += static_cast<size_t>(n);
      continue;
    }
    if (n < 0 && (errno == EAGAIN || errno == EINTR) && steadyNowS() < deadline) {
      pollfd p{fd_, POLLOUT, 0};
      ::poll(&p, 1, 10);
      continue;
    }
    const std::string why = std::string("send failed: ") + errnoText(errno);
    closeSocket(why);
    return Status::ioError("robot server " + uri() + " is disconnected (" + why +
                           "): reconnect when it runs again");
  }
  for (;;) {
    Expected<std::string> line = readLine(deadline);
    if (!line) {
      if (line.status().code() == StatusCode::Cancelled)
        return Status::ioError("robot server " + uri() + " did not answer within " +
                               seconds(options_.replyTimeoutS) +
                               " s (is the controller busy? a late answer will be ignored)");
      if (line.status().code() == StatusCode::IoError) {
        closeSocket(line.status().message());
        return Status::ioError("robot server " + uri() + " is disconnected (" +
                               line.status().message() + "): reconnect when it runs again");
      }
      setError(line.status().message());
      return line.status();
    }
    if (line->find_first_not_of(" \t") == std::string::npos) continue;  // blank line: keep-alive
    Expected<RobotReply> reply = parseRobotReply(*line, format_);
    if (!reply) {
      setError(reply.status().message());
      return reply.status();
    }
    if (reply->id && *reply->id != id) continue;  // the late answer to an earlier request
    if (reply->isError) {
      setError("robot side: " + reply->error);
      return Status::invalidInput("robot server " + uri() +
                                  " answered with an error: " + reply->error);
    }
    const double t1 = steadyNowS();
    RobotPose pose = reply->pose;
    pose.stampS = 0.5 * (t0 + t1);
    pose.roundTripS = t1 - t0;
    {
      std::lock_guard<std::mutex> g2(statusMutex_);
      lastPoseS_ = t1;
      lastRobotStatus_ = pose.status;
      lastError_.clear();
    }
    return pose;
  }
}

bool TcpRobot::connected() const { return open_; }

void TcpRobot::setError(const std::string& why) {
  std::lock_guard<std::mutex> g(statusMutex_);
  lastError_ = why;
}

std::string TcpRobot::error() const {
  std::lock_guard<std::mutex> g(statusMutex_);
  return lastError_;
}

Status TcpRobot::reconnect() {
  std::lock_guard<std::mutex> g(mutex_);
  closeSocket("reconnecting");
  return openSocket();
}

std::string TcpRobot::status() const {
  // Its own lock: the status bar must not wait for a request in flight.
  std::lock_guard<std::mutex> g(statusMutex_);
  std::string s = uri() + ": ";
  if (!open_) return s + "disconnected (" + lastError_ + ")";
  s += "connected";
  if (lastPoseS_ > 0) s += ", last pose " + seconds(steadyNowS() - lastPoseS_) + " s ago";
  if (!lastRobotStatus_.empty()) s += ", robot: " + lastRobotStatus_;
  if (!lastError_.empty()) s += "; last error: " + lastError_;
  return s;
}

}  // namespace hew::acquisition
