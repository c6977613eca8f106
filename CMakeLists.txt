cmake_minimum_required(VERSION 3.25)
# C is enabled because Debian's VTK CMake package (through MPI) needs it.
project(HandEyeWorkbench VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Hand-eye and robot-world calibration workbench")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HEW_BUILD_GUI "Build the Qt6/VTK workbench (widgets/ and the GUI of app/)" ON)
option(HEW_BUILD_TESTS "Build the tests" ON)
option(HEW_BUILD_BENCH "Build the Google Benchmark programs in tests/bench" ON)
# HEW_SANITIZE: OFF; ON or address (AddressSanitizer + UBSan); thread (ThreadSanitizer).
set(HEW_SANITIZE OFF CACHE STRING "Sanitizers: OFF, ON/address (ASan + UBSan) or thread (TSan)")
set_property(CACHE HEW_SANITIZE PROPERTY STRINGS OFF ON address thread)
# HEW_FUZZ: the libFuzzer harnesses of tests/fuzz (clang only; the `fuzz` preset).
option(HEW_FUZZ "Build the libFuzzer harnesses (clang), everything with ASan + UBSan" OFF)

# ccache, when installed, for every compiler unless the user chose a launcher
# (-DCMAKE_CXX_COMPILER_LAUNCHER=..., or the environment variable of that name); -DHEW_CCACHE=OFF
# turns it off.
find_program(HEW_CCACHE ccache)
if(HEW_CCACHE)
  foreach(lang C CXX)
    if(NOT CMAKE_${lang}_COMPILER_LAUNCHER)
      set(CMAKE_${lang}_COMPILER_LAUNCHER ${HEW_CCACHE})
    endif()
  endforeach()
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(HewHelpers)

if(HEW_SANITIZE STREQUAL "thread")
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
elseif(HEW_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
elseif(HEW_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# core/ dependencies
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc calib3d imgcodecs features2d aruco)
find_package(nlohmann_json REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(apriltag QUIET)

if(HEW_BUILD_GUI)
  # Order matters on Debian 12: Qt6 before VTK, and MPI's C bindings before VTK.
  find_package(Qt6 REQUIRED COMPONENTS Core Gui Widgets Concurrent Test)
  find_package(MPI COMPONENTS C)
  find_package(VTK REQUIRED COMPONENTS
    CommonCore CommonDataModel CommonColor FiltersSources FiltersCore RenderingCore
    RenderingOpenGL2 RenderingFreeType RenderingAnnotation InteractionStyle
    ChartsCore ViewsContext2D RenderingContextOpenGL2 IOImage)
endif()

if(HEW_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
endif()

add_subdirectory(core)
if(HEW_BUILD_GUI)
  add_subdirectory(widgets)
endif()
add_subdirectory(app)
add_subdirectory(resources)
if(HEW_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(HEW_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
add_subdirectory(packaging)
