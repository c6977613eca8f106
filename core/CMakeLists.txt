# One library per area, linking only lower areas. base and geometry are at the bottom.
hew_core_library(base SOURCES base/Status.cpp DEPS Threads::Threads)
add_subdirectory(geometry)
add_subdirectory(handeye)
foreach(area camera targets pose session sim jobs acquisition)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
