# Image-based visual servoing with a fixed camera (thesis chapter 5, issue 14): interaction
# matrices (§5.4), the control law with a variable or constant Jacobian (§5.5), the goal
# pattern by teaching, model or projective alignment (§5.6), windowed blob tracking (§5.9),
# the §5.7 simulation protocol and the §5.7–5.8 study. Qt-free.
hew_core_library(servo
  SOURCES Twist.cpp InteractionMatrix.cpp ServoRobot.cpp Servo.cpp GoalPattern.cpp
          BlobRenderer.cpp BlobTracker.cpp RenderedBlobCamera.cpp ServoScenario.cpp ServoSimulation.cpp ServoStudy.cpp ServoStudySummary.cpp
  DEPS hew::base hew::geometry hew::pose opencv_core)
# The servo on acquisition's simulated cell (its arm and camera), kept apart so that
# hew_servo stays free of acquisition's dependencies.
if(TARGET hew_acquisition)
  hew_core_library(servo_cell SOURCES CellServo.cpp DEPS hew::servo hew::acquisition)
endif()
