hew_add_gtest(camera_test SOURCES CameraTest.cpp DEPS hew::camera LABELS unit)
# Every offered distortion model against synthetic truth rendered with it (the fisheye one also
# from images rendered by core/sim).
if(TARGET hew_sim)
  hew_add_gtest(camera_models_test SOURCES DistortionModelsTest.cpp
                DEPS hew::camera hew::sim hew::targets LABELS unit)
endif()
