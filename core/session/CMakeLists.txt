hew_core_library(session
  SOURCES AtomicFile.cpp PoseCsv.cpp RobotPoseFormat.cpp Session.cpp SessionJson.cpp SessionImport.cpp SessionExport.cpp SessionExporter.cpp EasyHandEye.cpp RobotPoseTarget.cpp SessionPipeline.cpp SampleTargetPose.cpp ReprojectionRefinement.cpp CameraPoseNoise.cpp
          Assessment.cpp ResultJson.cpp CalibrationResultJson.cpp ConventionCheck.cpp
  DEPS hew::geometry hew::targets hew::camera hew::pose hew::handeye nlohmann_json::nlohmann_json yaml-cpp Ceres::ceres)
