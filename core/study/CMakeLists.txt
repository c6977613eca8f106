# The thesis' simulation studies of chapter 2 as controllers (Options + check + run with
# progress and stop, typed rows; CSV and markdown are pure functions of the rows), and the
# one adapter to the OpenCV peer that every comparison uses.
hew_core_library(study
  SOURCES OpenCvPeer.cpp StudyMarkdown.cpp HandEyeStudy.cpp HandEyeStudySummary.cpp
          RobotWorldStudy.cpp ProjectionStudy.cpp ResidualTables.cpp detail/HandEyeTrials.cpp
  DEPS hew::base hew::geometry hew::handeye hew::camera ${OpenCV_LIBS} Threads::Threads)
