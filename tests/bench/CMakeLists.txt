# Each *Bench.cpp is one Google Benchmark program linking every core library and OpenCV
# (the peer). Run them by hand: ./build/tests/bench/HandEyeBench --benchmark_counters_tabular=true
file(GLOB HEW_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*Bench.cpp)
foreach(src IN LISTS HEW_BENCH_SOURCES)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE benchmark::benchmark ${OpenCV_LIBS})
  target_compile_definitions(${name} PRIVATE HEW_DATASETS_DIR="${PROJECT_SOURCE_DIR}/../shared/datasets")
  foreach(lib base geometry handeye camera targets pose session sim jobs acquisition)
    if(TARGET hew_${lib})
      target_link_libraries(${name} PRIVATE hew_${lib})
    endif()
  endforeach()
endforeach()
