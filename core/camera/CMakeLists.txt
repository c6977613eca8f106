hew_core_library(camera
  SOURCES CameraIntrinsics.cpp IntrinsicsIo.cpp IntrinsicCalibration.cpp TargetPose.cpp ProjectionMatrix.cpp
  DEPS hew::base hew::geometry hew::targets Eigen3::Eigen ${OpenCV_LIBS} yaml-cpp)
