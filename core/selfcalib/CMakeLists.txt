hew_core_library(selfcalib
  SOURCES SelfCalibTypes.cpp Uniqueness.cpp Collineation.cpp MetricUpgrade.cpp ProjectiveBundle.cpp
          EuclideanBundle.cpp RoughStart.cpp SelfCalibration.cpp SelfCalibStudy.cpp SyntheticScene.cpp Tracks.cpp
  DEPS hew::base hew::geometry hew::camera hew::targets Ceres::ceres ${OpenCV_LIBS})
