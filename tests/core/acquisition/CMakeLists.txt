# Acquisition: Aravis' fake camera, the TCP protocol against the reference Python server on
# loopback, manual entry, folders, the simulated cell, the recorder and the advisor.
find_program(HEW_PYTHON3 NAMES python3 REQUIRED)
hew_add_gtest(acquisition_test
  SOURCES AravisCameraTest.cpp RobotReplyTest.cpp TcpRobotTest.cpp RobotServerLimitsTest.cpp ManualRobotTest.cpp CameraSourceTest.cpp
          SimulatedCellTest.cpp SampleRecorderTest.cpp NextPoseAdvisorTest.cpp
  DEPS hew::acquisition hew::session LABELS unit)
target_compile_definitions(acquisition_test PRIVATE HEW_PYTHON3="${HEW_PYTHON3}")
