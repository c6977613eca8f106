# End-to-end tests of the command line: each *Test.cpp runs commands through hew_cli or
# the installed executable path given in HEW_CLI_EXE.
file(GLOB HEW_APP_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*Test.cpp)
foreach(src IN LISTS HEW_APP_TESTS)
  get_filename_component(name ${src} NAME_WE)
  hew_add_gtest(app_${name} SOURCES ${src} DEPS hew_cli LABELS e2e)
  target_compile_definitions(app_${name} PRIVATE HEW_CLI_EXE="$<TARGET_FILE:handeye-workbench>")
  add_dependencies(app_${name} handeye-workbench)
endforeach()
# tests/app/gui mirrors app/gui: the document and its undo commands, without a window.
if(HEW_BUILD_GUI AND TARGET hew_gui)
  add_executable(SessionDocumentTest gui/SessionDocumentTest.cpp)
  target_link_libraries(SessionDocumentTest PRIVATE hew_gui Qt6::Test GTest::gtest)
  add_test(NAME SessionDocumentTest COMMAND SessionDocumentTest)
  set_tests_properties(SessionDocumentTest PROPERTIES LABELS unit TIMEOUT 120
                       ENVIRONMENT "DISPLAY=;QT_QPA_PLATFORM=offscreen")
endif()
