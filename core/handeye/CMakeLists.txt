hew_core_library(handeye
  SOURCES HandEye.cpp Determinacy.cpp HandEyeMethods.cpp HandEyeNames.cpp RotationSolvers.cpp NonlinearSolver.cpp MaximumLikelihood.cpp VarianceComponents.cpp Validation.cpp Outliers.cpp ProjectionHandEye.cpp RobotWorld.cpp
  DEPS hew::geometry Ceres::ceres)
