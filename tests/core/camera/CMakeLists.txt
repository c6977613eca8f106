hew_add_gtest(camera_test SOURCES CameraTest.cpp DEPS hew::camera LABELS unit)
