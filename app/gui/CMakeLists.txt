# hew_gui: the workbench's main window, its panels, the job runner, the document with its
# undo stack, the report figures and the `gui` subcommand. Linked into handeye-workbench and the widget tests.
set(CMAKE_AUTOMOC ON)
file(GLOB HEW_GUI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_library(hew_gui STATIC ${HEW_GUI_SOURCES} ${PROJECT_SOURCE_DIR}/resources/workbench.qrc)
set_target_properties(hew_gui PROPERTIES AUTORCC ON)
target_include_directories(hew_gui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/.. ${PROJECT_SOURCE_DIR})
target_compile_options(hew_gui PRIVATE -Wall -Wextra)
# hew_gui uses only the header of the CLI table (cli/Command.h, cli/ReportFigures.h): it does
# not link the CLI library, which stays Qt-free.
target_include_directories(hew_gui PUBLIC ${PROJECT_SOURCE_DIR}/app)
target_link_libraries(hew_gui PUBLIC hew_widgets hew_jobs hew_acquisition hew_sim CLI11::CLI11 Qt6::Concurrent Qt6::Widgets)
if(TARGET hew_session)
  target_link_libraries(hew_gui PUBLIC hew_session)
endif()
# The self-calibration and servo pages (issues 13, 14) run the same core code as their commands.
target_link_libraries(hew_gui PUBLIC hew_selfcalib_session hew_servo)
target_compile_definitions(hew_gui PUBLIC HEW_PROJECTS_DIR="${PROJECT_SOURCE_DIR}/projects"
  HEW_INSTALLED_PROJECTS_DIR="${CMAKE_INSTALL_PREFIX}/share/handeye-workbench/projects")
