#pragma once
// RAII owner of an apriltag_family_t created by name ("tag36h11", ...).

#include <memory>
#include <string>

struct apriltag_family;

namespace hew::targets {

class AprilTagFamily {
 public:
  explicit AprilTagFamily(const std::string& name);
  ~AprilTagFamily();
  AprilTagFamily(const AprilTagFamily&) = delete;
  AprilTagFamily& operator=(const AprilTagFamily&) = delete;

  bool valid() const { return family_ != nullptr; }
  apriltag_family* get() const { return family_; }
  int tagCount() const;
  // total_width and width_at_border of the family: the black border spans width_at_border
  // cells of the total_width × total_width tag image.
  int totalWidth() const;
  int borderWidth() const;

 private:
  std::string name_;
  apriltag_family* family_ = nullptr;
};

}  // namespace hew::targets
