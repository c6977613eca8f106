# Live acquisition (issue 7): camera sources (GenICam through Aravis, V4L2 through OpenCV,
# image folders), robot pose sources (TCP JSON lines, manual entry), the simulated cell and
# the sample recorder, plus the guided mode's next-pose advisor. Qt-free.
find_package(PkgConfig REQUIRED)
# GLOBAL: the imported target must resolve wherever hew_acquisition (static) is linked.
pkg_check_modules(ARAVIS REQUIRED IMPORTED_TARGET GLOBAL aravis-0.8)
hew_core_library(acquisition
  SOURCES Clock.cpp CameraSource.cpp AravisCamera.cpp V4l2Camera.cpp FolderCamera.cpp
          RobotPoseSource.cpp RobotReply.cpp TcpRobot.cpp ManualRobot.cpp SimulatedCell.cpp
          SampleRecorder.cpp NextPoseAdvisor.cpp
  DEPS hew::base hew::geometry hew::camera hew::targets hew::session hew::sim hew::handeye
       opencv_videoio opencv_imgcodecs opencv_imgproc)
target_link_libraries(hew_acquisition PRIVATE PkgConfig::ARAVIS)
