find_package(apriltag REQUIRED)
hew_core_library(targets
  SOURCES TargetSpec.cpp ArucoDictionary.cpp AprilTagFamily.cpp TargetLayout.cpp TargetDetector.cpp ImageFile.cpp
          ChessboardDetector.cpp CharucoDetector.cpp AprilTagDetector.cpp CircleGridDetector.cpp
  DEPS hew::base hew::geometry Eigen3::Eigen ${OpenCV_LIBS} apriltag::apriltag apriltag::apriltag-utils Threads::Threads)
