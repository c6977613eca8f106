# One library per area, linking only lower areas. base and geometry are at the bottom.
hew_core_library(base SOURCES base/Status.cpp base/JsonRead.cpp base/NumberParse.cpp base/NumberFormat.cpp
  DEPS Threads::Threads nlohmann_json::nlohmann_json)
add_subdirectory(geometry)
add_subdirectory(handeye)
# HEW_CORE_AREAS restricts the optional areas (for a developer building one part).
set(HEW_CORE_AREAS "camera;targets;pose;session;sim;jobs;acquisition;servo;selfcalib" CACHE STRING "Optional core areas to build")
foreach(area IN LISTS HEW_CORE_AREAS)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
# The studies (and the OpenCV peer adapter that tests and benchmarks share) come with camera,
# whatever HEW_CORE_AREAS lists: tests of several areas use them.
if(TARGET hew_camera AND NOT TARGET hew_study)
  add_subdirectory(study)
endif()
