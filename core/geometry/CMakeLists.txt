hew_core_library(geometry
  SOURCES Rotation.cpp Quaternion.cpp Rigid3.cpp Screw.cpp DualQuaternion.cpp RotationMean.cpp
  DEPS hew::base Eigen3::Eigen)
