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
# A widget test: a real window under Xvfb (started by the test's command), label gui.
# Not under ThreadSanitizer (label threads): Debian's Qt is not built with it, and a queued
# call between our threads synchronises inside Qt where TSan cannot see it, so it reports
# each hand-off as a race in our own code (docs/dev/TESTING.md).
function(hew_add_window_test name timeout)
  add_executable(${name} ${name}.cpp)
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_link_libraries(${name} PRIVATE hew_gui Qt6::Test)
  target_compile_definitions(${name} PRIVATE HEW_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    HEW_WORKBENCH_EXE="$<TARGET_FILE:handeye-workbench>")
  add_dependencies(${name} handeye-workbench)
  if(HEW_XVFB_RUN)
    add_test(NAME ${name} COMMAND ${HEW_XVFB_RUN} -a -s "-screen 0 1920x1080x24" $<TARGET_FILE:${name}>)
  else()
    add_test(NAME ${name} COMMAND ${name})
  endif()
  set_tests_properties(${name} PROPERTIES LABELS gui TIMEOUT ${timeout} ENVIRONMENT "HEW_NO_DIALOGS=1")
endfunction()

hew_add_window_test(MainWindowTest 300)
# Autosave and recovery of every kind of session, with the real prompts answered (issue 15).
hew_add_window_test(AutosaveTest 300)
# Every error names its file (and line) and what to do, in place; nothing is rewritten.
hew_add_window_test(ErrorReportTest 300)
# The guided path from setup to an export in every format and a reopen, at 1366×768 and
# 1920×1080 (issue 15).
hew_add_window_test(GuidedPathTest 600)
# The self-calibration and visual-servoing pages (issues 13, 14).
hew_add_window_test(PagesTest 600)
# Random actions on the sample and a synthetic session (issue 17): no crash, no stuck worker.
hew_add_window_test(MonkeyTest 900)
# The intrinsics dock: load, bad file, calibrate in the worker, undo (issue 15).
hew_add_window_test(IntrinsicsPanelTest 300)
# What a technician reads at 1366×768 and 1920×1080: one suggestion, the 3D camera kept per
# session, unoverlapped labels, legends and columns, readable docks (issue 15).
hew_add_window_test(WorkbenchLayoutTest 600)
