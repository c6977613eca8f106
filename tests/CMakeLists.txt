add_subdirectory(core)
add_subdirectory(app)
add_subdirectory(packaging)
foreach(dir widgets)
  if(HEW_BUILD_GUI AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
if(HEW_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

# core/ must stay free of Qt and VTK (CONVENTIONS.md): this test fails the suite if a file
# under core/ includes one of their headers.
add_test(NAME core_has_no_qt_or_vtk
  COMMAND ${CMAKE_COMMAND} -DCORE_DIR=${PROJECT_SOURCE_DIR}/core
          -P ${PROJECT_SOURCE_DIR}/cmake/CheckCoreIncludes.cmake)
set_tests_properties(core_has_no_qt_or_vtk PROPERTIES LABELS unit)
