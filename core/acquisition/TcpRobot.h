#pragma once
// The robot side over TCP, one JSON object per line (acquisition/RobotReply.h): the
// workbench asks {"get":"pose","id":N} and waits for the reply carrying the same id; a
// reply with another id (late, after a timeout) is dropped. A malformed line is a clear
// Status and the connection stays; a closed connection turns connected() false until
// reconnect(). POSIX sockets, no extra library.

#include "acquisition/RobotPoseSource.h"

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>

namespace hew::acquisition {

struct TcpRobotOptions {
  double connectTimeoutS = 2.0;
  double replyTimeoutS = 1.0;
  bool check(std::string* why) const;
};

class TcpRobot final : public RobotPoseSource {
 public:
  static Expected<std::unique_ptr<TcpRobot>> connect(const std::string& host, int port,
                                                     const session::RobotPoseFormat& format,
                                                     const TcpRobotOptions& options = {});
  // "tcp://HOST:PORT" ("[::1]:PORT" for IPv6).
  static Expected<std::unique_ptr<TcpRobot>> connect(const std::string& uri,
                                                     const session::RobotPoseFormat& format,
                                                     const TcpRobotOptions& options = {});
  ~TcpRobot() override;

  std::string uri() const override;
  Expected<RobotPose> currentPose() override;
  bool connected() const override;
  Status reconnect() override;
  std::string status() const override;

 private:
  TcpRobot() = default;
  Status openSocket();
  void closeSocket(const std::string& why);
  // One line (without the newline) before `deadlineS`; Cancelled on timeout, IoError when closed.
  Expected<std::string> readLine(double deadlineS);
  void setError(const std::string& why);
  std::string error() const;

  std::string host_;
  int port_ = 0;
  session::RobotPoseFormat format_;
  TcpRobotOptions options_;
  int fd_ = -1;
  std::string buffer_;
  uint64_t nextId_ = 0;
  std::atomic<bool> open_{false};
  mutable std::mutex mutex_;  // the socket and its buffer (one request at a time)
  // What status() shows, under its own lock so that the status bar never waits on a request.
  double lastPoseS_ = 0;
  std::string lastRobotStatus_, lastError_;
  mutable std::mutex statusMutex_;
};

}  // namespace hew::acquisition
