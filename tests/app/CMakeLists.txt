# End-to-end tests of the command line: each *Test.cpp runs commands through hew_cli or
# the installed executable path given in HEW_CLI_EXE.
file(GLOB HEW_APP_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*Test.cpp)
foreach(src IN LISTS HEW_APP_TESTS)
  get_filename_component(name ${src} NAME_WE)
  hew_add_gtest(app_${name} SOURCES ${src} DEPS hew_cli LABELS e2e)
  target_compile_definitions(app_${name} PRIVATE HEW_CLI_EXE="$<TARGET_FILE:handeye-workbench>")
  add_dependencies(app_${name} handeye-workbench)
  target_include_directories(app_${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
endforeach()
# tests/app/gui mirrors app/gui: the document and its undo commands, without a window.
if(HEW_BUILD_GUI AND TARGET hew_gui)
  add_executable(SessionDocumentTest gui/SessionDocumentTest.cpp)
  target_link_libraries(SessionDocumentTest PRIVATE hew_gui Qt6::Test GTest::gtest)
  add_test(NAME SessionDocumentTest COMMAND SessionDocumentTest)
  set_tests_properties(SessionDocumentTest PROPERTIES LABELS unit TIMEOUT 120
                       ENVIRONMENT "DISPLAY=;QT_QPA_PLATFORM=offscreen")
  # The session MIME type and the desktop entry (resources/mime, resources/*.desktop).
  add_executable(SessionMimeTypeTest gui/SessionMimeTypeTest.cpp)
  target_link_libraries(SessionMimeTypeTest PRIVATE Qt6::Core GTest::gtest)
  target_compile_definitions(SessionMimeTypeTest PRIVATE HEW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME SessionMimeTypeTest COMMAND SessionMimeTypeTest)
  set_tests_properties(SessionMimeTypeTest PROPERTIES LABELS unit TIMEOUT 60
                       ENVIRONMENT "DISPLAY=;QT_QPA_PLATFORM=offscreen")
  # The guided and live panels against `acquire --suggest` (the CLI executable, simulated cell).
  add_executable(GuidedPanelsTest gui/GuidedPanelsTest.cpp)
  set_target_properties(GuidedPanelsTest PROPERTIES AUTOMOC ON)
  target_link_libraries(GuidedPanelsTest PRIVATE hew_gui Qt6::Test)
  target_compile_definitions(GuidedPanelsTest PRIVATE
    HEW_WORKBENCH_EXE="$<TARGET_FILE:handeye-workbench>")
  add_dependencies(GuidedPanelsTest handeye-workbench)
  add_test(NAME gui_guided_acquisition COMMAND GuidedPanelsTest)
  set_tests_properties(gui_guided_acquisition PROPERTIES LABELS "gui;e2e" TIMEOUT 300
                       ENVIRONMENT "DISPLAY=;QT_QPA_PLATFORM=offscreen;HEW_NO_DIALOGS=1")
endif()
# The corpus runs the executable once per case (211 cases, about 1 s each on a loaded machine).
set_tests_properties(app_CorpusTest PROPERTIES TIMEOUT 1800)
# The README's generated study tables equal what the binary gives (tools/update-study-tables.sh
# --check: every study at the README's parameters, about 70 s on 2 cores).
add_test(NAME readme_study_tables
  COMMAND bash ${PROJECT_SOURCE_DIR}/tools/update-study-tables.sh --check
          $<TARGET_FILE:handeye-workbench> ${PROJECT_SOURCE_DIR}/README.md)
set_tests_properties(readme_study_tables PROPERTIES LABELS slow TIMEOUT 1200
  ENVIRONMENT "HEW_DATASETS_DIR=${PROJECT_SOURCE_DIR}/../shared/datasets")
