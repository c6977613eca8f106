#include "targets/AprilTagFamily.h"

extern "C" {
#include <apriltag.h>

#include <tag16h5.h>
#include <tag25h9.h>
#include <tag36h10.h>
#include <tag36h11.h>
#include <tagCircle21h7.h>
#include <tagCircle49h12.h>
#include <tagCustom48h12.h>
#include <tagStandard41h12.h>
#include <tagStandard52h13.h>
}

namespace hew::targets {

namespace {
struct Entry {
  const char* name;
  apriltag_family_t* (*create)();
  void (*destroy)(apriltag_family_t*);
};
const Entry kFamilies[] = {{"tag36h11", tag36h11_create, tag36h11_destroy},
                           {"tag36h10", tag36h10_create, tag36h10_destroy},
                           {"tag25h9", tag25h9_create, tag25h9_destroy},
                           {"tag16h5", tag16h5_create, tag16h5_destroy},
                           {"tagCircle21h7", tagCircle21h7_create, tagCircle21h7_destroy},
                           {"tagCircle49h12", tagCircle49h12_create, tagCircle49h12_destroy},
                           {"tagCustom48h12", tagCustom48h12_create, tagCustom48h12_destroy},
                           {"tagStandard41h12", tagStandard41h12_create, tagStandard41h12_destroy},
                           {"tagStandard52h13", tagStandard52h13_create, tagStandard52h13_destroy}};
}  // namespace

AprilTagFamily::AprilTagFamily(const std::string& name) : name_(name) {
  for (const auto& e : kFamilies)
    if (name == e.name) family_ = e.create();
}

AprilTagFamily::~AprilTagFamily() {
  if (!family_) return;
  for (const auto& e : kFamilies)
    if (name_ == e.name) e.destroy(family_);
}

int AprilTagFamily::tagCount() const { return family_ ? static_cast<int>(family_->ncodes) : 0; }
int AprilTagFamily::totalWidth() const { return family_ ? family_->total_width : 0; }
int AprilTagFamily::borderWidth() const { return family_ ? family_->width_at_border : 0; }

}  // namespace hew::targets
