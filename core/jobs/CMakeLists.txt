hew_core_library(jobs
  SOURCES Calibration.cpp Report.cpp GuidedAcquisition.cpp SimulatedCellLink.cpp
  DEPS hew::session hew::handeye hew::targets hew::acquisition)
