# Controllers shared by the CLI, the GUI and headless runs. GuidedAcquisition drives the
# next-pose advisor and the simulated cell, so jobs links acquisition: a HEW_CORE_AREAS with
# jobs needs acquisition too.
hew_core_library(jobs
  SOURCES Calibration.cpp Report.cpp GuidedAcquisition.cpp SimulatedCellLink.cpp ImageIntrinsics.cpp
  DEPS hew::session hew::handeye hew::targets hew::acquisition)
