hew_core_library(handeye
  SOURCES HandEye.cpp RotationSolvers.cpp NonlinearSolver.cpp ProjectionHandEye.cpp
  DEPS hew::geometry Ceres::ceres)
