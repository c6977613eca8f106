hew_core_library(selfcalib
  SOURCES SelfCalibTypes.cpp Uniqueness.cpp Collineation.cpp MetricUpgrade.cpp ProjectiveBundle.cpp
          EuclideanBundle.cpp RoughStart.cpp SelfCalibration.cpp SelfCalibStudy.cpp SyntheticScene.cpp Tracks.cpp
  DEPS hew::base hew::geometry hew::camera hew::targets Ceres::ceres ${OpenCV_LIBS})
# The inputs of a run (a session's tracks, the synthetic scene) shared by `selfcalibrate` and
# the GUI page; kept apart so that hew_selfcalib does not depend on session.
if(TARGET hew_session)
  hew_core_library(selfcalib_session SOURCES SelfCalibInput.cpp DEPS hew::selfcalib hew::session)
endif()
