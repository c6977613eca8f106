#pragma once
// Starts resources/robot-server/hew_robot_server.py with python3 on a free loopback port
// (the server prints "listening on HOST:PORT") and stops it (SIGTERM) when destroyed.
#include <csignal>
#include <cstdio>
#include <cstring>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

class RobotServerProcess {
 public:
  explicit RobotServerProcess(const std::vector<std::string>& args, int port = 0) {
    int fds[2];
    if (::pipe(fds) != 0) return;
    pid_ = ::fork();
    if (pid_ == 0) {
      ::dup2(fds[1], STDOUT_FILENO);
      ::close(fds[0]);
      std::vector<std::string> all = {
          HEW_PYTHON3, std::string(HEW_SOURCE_DIR) + "/resources/robot-server/hew_robot_server.py",
          "--host",    "127.0.0.1",
          "--port",    std::to_string(port)};
      all.insert(all.end(), args.begin(), args.end());
      std::vector<char*> argv;
      for (auto& a : all) argv.push_back(a.data());
      argv.push_back(nullptr);
      ::execv(HEW_PYTHON3, argv.data());
      std::_Exit(127);
    }
    ::close(fds[1]);
    FILE* out = ::fdopen(fds[0], "r");
    char line[256] = {0};
    if (out && std::fgets(line, sizeof line, out)) {
      const char* colon = std::strrchr(line, ':');
      if (colon) port_ = std::atoi(colon + 1);
    }
    out_ = out;
  }
  ~RobotServerProcess() { stop(); }
  void stop() {
    if (pid_ > 0) {
      ::kill(pid_, SIGTERM);
      int status = 0;
      ::waitpid(pid_, &status, 0);
      pid_ = -1;
    }
    if (out_) std::fclose(out_);
    out_ = nullptr;
  }
  int port() const { return port_; }
  std::string uri() const { return "tcp://127.0.0.1:" + std::to_string(port_); }

 private:
  pid_t pid_ = -1;
  int port_ = 0;
  FILE* out_ = nullptr;
};
