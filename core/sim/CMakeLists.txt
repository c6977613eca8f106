hew_core_library(sim
  SOURCES TargetRenderer.cpp SyntheticSession.cpp
  DEPS hew::base hew::geometry hew::targets hew::camera hew::session hew::handeye ${OpenCV_LIBS})
