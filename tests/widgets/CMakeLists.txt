# Widget tests (label gui) run a real window under Xvfb, started by the test itself
# (xvfb-run -a). Image tests (label render) and the headless report test (label e2e) run
# with no display at all (DISPLAY unset).
hew_add_gtest(RenderTest SOURCES RenderTest.cpp DEPS hew_widgets hew_jobs LABELS render TIMEOUT 120)
set_tests_properties(RenderTest PROPERTIES ENVIRONMENT "DISPLAY=;QT_QPA_PLATFORM=offscreen")

hew_add_gtest(HeadlessReportTest SOURCES HeadlessReportTest.cpp DEPS hew_widgets Qt6::Gui nlohmann_json::nlohmann_json
              LABELS e2e TIMEOUT 300)
target_compile_definitions(HeadlessReportTest PRIVATE HEW_WORKBENCH_EXE="$<TARGET_FILE:handeye-workbench>")
add_dependencies(HeadlessReportTest handeye-workbench)

find_program(HEW_XVFB_RUN xvfb-run)
add_executable(MainWindowTest MainWindowTest.cpp)
set_target_properties(MainWindowTest PROPERTIES AUTOMOC ON)
target_link_libraries(MainWindowTest PRIVATE hew_gui Qt6::Test)
target_compile_definitions(MainWindowTest PRIVATE HEW_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  HEW_WORKBENCH_EXE="$<TARGET_FILE:handeye-workbench>")
add_dependencies(MainWindowTest handeye-workbench)
if(HEW_XVFB_RUN)
  add_test(NAME MainWindowTest COMMAND ${HEW_XVFB_RUN} -a -s "-screen 0 1920x1080x24" $<TARGET_FILE:MainWindowTest>)
else()
  add_test(NAME MainWindowTest COMMAND MainWindowTest)
endif()
# Not under ThreadSanitizer (label threads): Debian's Qt is not built with it, and a queued
# call between our threads synchronises inside Qt where TSan cannot see it, so it reports
# each hand-off as a race in our own code (docs/dev/TESTING.md).
set_tests_properties(MainWindowTest PROPERTIES LABELS gui TIMEOUT 300 ENVIRONMENT "HEW_NO_DIALOGS=1")

# The self-calibration and visual-servoing pages (issues 13, 14), same set-up as MainWindowTest.
add_executable(PagesTest PagesTest.cpp)
set_target_properties(PagesTest PROPERTIES AUTOMOC ON)
target_link_libraries(PagesTest PRIVATE hew_gui Qt6::Test)
target_compile_definitions(PagesTest PRIVATE HEW_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  HEW_WORKBENCH_EXE="$<TARGET_FILE:handeye-workbench>")
add_dependencies(PagesTest handeye-workbench)
if(HEW_XVFB_RUN)
  add_test(NAME PagesTest COMMAND ${HEW_XVFB_RUN} -a -s "-screen 0 1920x1080x24" $<TARGET_FILE:PagesTest>)
else()
  add_test(NAME PagesTest COMMAND PagesTest)
endif()
set_tests_properties(PagesTest PROPERTIES LABELS gui TIMEOUT 600 ENVIRONMENT "HEW_NO_DIALOGS=1")
