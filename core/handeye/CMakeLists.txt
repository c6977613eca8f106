hew_core_library(handeye
  SOURCES HandEye.cpp HandEyeNames.cpp RotationSolvers.cpp NonlinearSolver.cpp ProjectionHandEye.cpp RobotWorld.cpp
  DEPS hew::geometry Ceres::ceres)
