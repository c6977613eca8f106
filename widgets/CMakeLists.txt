# hew_widgets: everything a person sees (Qt6 widgets, the VTK scene and plot builders) and
# the EGL offscreen renderer of the headless report. VTK is linked PRIVATE: no VTK type
# appears in a public header here (the detail/ headers are private to this library).
# VTK::GUISupportQt is deliberately NOT used: Debian builds it against Qt5 and it crashes
# when mixed with Qt6; VtkView renders vtkGenericOpenGLRenderWindow on its own EGL context.
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)

set(CMAKE_AUTOMOC ON)
file(GLOB HEW_WIDGETS_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h
  ${CMAKE_CURRENT_SOURCE_DIR}/detail/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/detail/*.h)
add_library(hew_widgets STATIC ${HEW_WIDGETS_SOURCES})
add_library(hew::widgets ALIAS hew_widgets)
target_include_directories(hew_widgets PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/core)
target_compile_options(hew_widgets PRIVATE -Wall -Wextra)
set_target_properties(hew_widgets PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(hew_widgets
  PUBLIC Qt6::Core Qt6::Gui Qt6::Widgets Qt6::Concurrent hew_geometry hew_base
  PRIVATE ${VTK_LIBRARIES} OpenGL::EGL OpenGL::OpenGL OpenGL::GLX ${CMAKE_DL_LIBS})
if(TARGET hew_handeye)
  target_link_libraries(hew_widgets PUBLIC hew_handeye hew_session hew_camera hew_targets)
endif()
# VTK's factory overrides (vtkRenderer -> vtkOpenGLRenderer, ...) must be registered.
vtk_module_autoinit(TARGETS hew_widgets MODULES ${VTK_LIBRARIES})
# GlxewShim.cpp replaces GLEW's glxewInit so that VTK initialises on an EGL context with no
# X display; the executable must export it (libGLEW calls it through its PLT) and pull the
# object out of this static archive.
target_link_options(hew_widgets INTERFACE
  "LINKER:--undefined=glxewInit" "LINKER:--export-dynamic-symbol=glxewInit")
