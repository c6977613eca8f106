hew_core_library(jobs
  SOURCES Calibration.cpp Report.cpp
  DEPS hew::session hew::handeye)
