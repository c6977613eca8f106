# hew_core_library(NAME SOURCES ... DEPS ...): one CMake library per core/<area>.
function(hew_core_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(hew_${name} STATIC ${ARG_SOURCES})
  target_include_directories(hew_${name} PUBLIC ${PROJECT_SOURCE_DIR}/core)
  target_link_libraries(hew_${name} PUBLIC ${ARG_DEPS})
  target_compile_options(hew_${name} PRIVATE -Wall -Wextra)
  set_target_properties(hew_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  add_library(hew::${name} ALIAS hew_${name})
endfunction()

# hew_add_gtest(NAME SOURCES ... DEPS ... LABELS ...)
function(hew_add_gtest name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    HEW_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    HEW_DATASETS_DIR="${PROJECT_SOURCE_DIR}/../shared/datasets")
  add_test(NAME ${name} COMMAND ${name})
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  # The threaded tests (label threads, run under ThreadSanitizer by the debug-tsan preset):
  # acquisition_test, any core/jobs test (jobs*_test), and any test given LABELS ... threads.
  if(name MATCHES "^(acquisition|jobs.*)_test$" AND NOT "threads" IN_LIST ARG_LABELS)
    list(APPEND ARG_LABELS threads)
  endif()
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 600)
  endif()
  set_tests_properties(${name} PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT ${ARG_TIMEOUT})
  # `unit_tests` builds every test labelled unit (the debug-asan preset and .ci/run use it).
  if("unit" IN_LIST ARG_LABELS)
    if(NOT TARGET unit_tests)
      add_custom_target(unit_tests)
    endif()
    add_dependencies(unit_tests ${name})
  endif()
  if("threads" IN_LIST ARG_LABELS)
    hew_threaded_test_target(${name})
  endif()
endfunction()

# hew_threaded_test_target(TARGET): adds TARGET to `threaded_tests`, the build target of the
# debug-tsan preset (the test itself must carry the label threads).
function(hew_threaded_test_target name)
  if(NOT TARGET threaded_tests)
    add_custom_target(threaded_tests)
  endif()
  add_dependencies(threaded_tests ${name})
endfunction()
