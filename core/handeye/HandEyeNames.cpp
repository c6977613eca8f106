// The names of setups, motion sets, methods and frames used on the command line, in files
// and in the GUI, and their parsing (split from HandEye.cpp: one idea per file).
#include "handeye/HandEye.h"

namespace hew::handeye {

const char* setupName(Setup s) { return s == Setup::EyeInHand ? "eye-in-hand" : "eye-to-hand"; }

FrameNames frameNames(Setup s) {
  if (s == Setup::EyeInHand)
    return {"gripper_from_camera", "camera_from_gripper", "base_from_target", "base_from_target"};
  return {"base_from_camera", "camera_from_base", "gripper_from_target", "base_from_camera"};
}

const char* motionSetName(MotionSet m) {
  switch (m) {
    case MotionSet::Auto:
      return "auto";
    case MotionSet::First:
      return "first";
    case MotionSet::Consecutive:
      return "consecutive";
    case MotionSet::AllPairs:
      return "all-pairs";
  }
  return "?";
}

const char* methodName(Method m) {
  switch (m) {
    case Method::TsaiLenz:
      return "tsai-lenz";
    case Method::Quaternion:
      return "quaternion";
    case Method::Nonlinear:
      return "nonlinear";
    case Method::NonlinearReduced:
      return "nonlinear-reduced";
    case Method::TsaiLenzWeighted:
      return "tsai-lenz-weighted";
    case Method::QuaternionWeighted:
      return "quaternion-weighted";
    case Method::MaximumLikelihood:
      return "maximum-likelihood";
  }
  return "?";
}

bool parseMethod(const std::string& name, Method* out) {
  for (Method m :
       {Method::TsaiLenz, Method::Quaternion, Method::Nonlinear, Method::NonlinearReduced,
        Method::TsaiLenzWeighted, Method::QuaternionWeighted, Method::MaximumLikelihood})
    if (name == methodName(m)) {
      *out = m;
      return true;
    }
  return false;
}

std::vector<Method> HandEyeOptions::defaultMethods() {
  return {Method::TsaiLenzWeighted, Method::QuaternionWeighted, Method::Nonlinear,
          Method::MaximumLikelihood};
}

bool parseMotionSet(const std::string& name, MotionSet* out) {
  for (MotionSet m :
       {MotionSet::Auto, MotionSet::First, MotionSet::Consecutive, MotionSet::AllPairs})
    if (name == motionSetName(m)) {
      *out = m;
      return true;
    }
  return false;
}

bool parseSetup(const std::string& name, Setup* out) {
  if (name == "eye-in-hand")
    *out = Setup::EyeInHand;
  else if (name == "eye-to-hand")
    *out = Setup::EyeToHand;
  else
    return false;
  return true;
}

}  // namespace hew::handeye
