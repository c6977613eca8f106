#include "acquisition/RobotPoseSource.h"

#include "acquisition/ManualRobot.h"
#include "acquisition/TcpRobot.h"

namespace hew::acquisition {

RobotPoseSource::~RobotPoseSource() = default;

Expected<std::unique_ptr<RobotPoseSource>> openRobot(const std::string& uri,
                                                     const session::RobotPoseFormat& format) {
  if (uri.rfind("tcp://", 0) == 0) {
    auto r = TcpRobot::connect(uri, format);
    if (!r) return r.status();
    return std::unique_ptr<RobotPoseSource>(std::move(*r));
  }
  if (uri == "manual")
    return std::unique_ptr<RobotPoseSource>(std::make_unique<ManualRobot>(format));
  if (uri == "sim")
    return Status::invalidInput(
        "the 'sim' robot belongs to a simulated cell: create a SimulatedCell and use its robot()");
  return Status::invalidInput("unknown robot '" + uri + "': use tcp://HOST:PORT, manual or sim");
}

}  // namespace hew::acquisition
