# hew_cli: the Qt-free command-line front end (every subcommand), linked into the
# handeye-workbench executable and into the e2e tests. A command is one file in cli/;
# new files are picked up by the glob and listed in cli/Commands.cpp.
file(GLOB HEW_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_library(hew_cli STATIC ${HEW_CLI_SOURCES})
target_include_directories(hew_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/core)
target_compile_options(hew_cli PRIVATE -Wall -Wextra)
target_link_libraries(hew_cli PUBLIC CLI11::CLI11 nlohmann_json::nlohmann_json)
foreach(lib base geometry handeye camera targets pose session sim jobs acquisition)
  if(TARGET hew_${lib})
    target_link_libraries(hew_cli PUBLIC hew_${lib})
    string(TOUPPER ${lib} LIB)
    target_compile_definitions(hew_cli PUBLIC HEW_HAVE_${LIB}=1)
  endif()
endforeach()
target_compile_definitions(hew_cli PUBLIC HEW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(handeye-workbench main.cpp)
target_link_libraries(handeye-workbench PRIVATE hew_cli)
if(HEW_BUILD_GUI AND TARGET hew_widgets)
  target_link_libraries(handeye-workbench PRIVATE hew_widgets)
  target_compile_definitions(handeye-workbench PRIVATE HEW_HAVE_GUI=1)
endif()
install(TARGETS handeye-workbench RUNTIME DESTINATION bin)
