cmake_minimum_required(VERSION 3.25)
project(facsrig VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(FACSRIG_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FACSRIG_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(FACSRIG_BENCH "Build benchmarks" ON)
option(FACSRIG_DLIB "Build tools/landmark-check when dlib (libdlib-dev) is installed" ON)
option(FACSRIG_TESTS "Build tests" ON)

# Rebuilds (the test command builds three trees) reuse ccache where it is installed.
find_program(FACSRIG_CCACHE ccache)
if(FACSRIG_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_C_COMPILER_LAUNCHER ${FACSRIG_CCACHE})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${FACSRIG_CCACHE})
endif()

add_compile_options(-Wall -Wextra -Wpedantic)
if(FACSRIG_FUZZ)
  # Instrument everything for libFuzzer (clang only); targets link -fsanitize=fuzzer.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(FACSRIG_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(nlohmann_json 3.10 REQUIRED)
find_package(glm REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
find_package(CLI11 REQUIRED)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

if(FACSRIG_TESTS)
  # Before the plug-ins: each plug-in folder declares its own tests.
  enable_testing()
  find_package(GTest REQUIRED)
  include(FacsrigTest)
endif()

# The source tree's assets, for tests (the facsrig binary finds its data itself: src/runtime/assets.hpp).
set(FACSRIG_SOURCE_ASSETS "${CMAKE_CURRENT_SOURCE_DIR}/assets")

# One include root: a header is named by its module, "core/log.hpp",
# "render/renderer.hpp" (under src/), "input/mapping.hpp", "devices/...",
# "plugins/osc/osc_plugin.hpp" (at the top). tools/check-layers checks the
# direction of every include.
set(FACSRIG_INCLUDE_ROOTS ${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})

add_subdirectory(src/image)
add_subdirectory(src/core)
add_subdirectory(src/model)
add_subdirectory(src/render)
add_subdirectory(src/net)
add_subdirectory(input)
add_subdirectory(devices)
add_subdirectory(src/session)
add_subdirectory(src/runtime)
add_subdirectory(plugins)
add_subdirectory(src/app)
add_subdirectory(tools/facegen)
add_subdirectory(tools/contact-sheet)
if(FACSRIG_DLIB)
  add_subdirectory(tools/landmark-check)  # optional: only when dlib-1 is found
endif()
include(cmake/Install.cmake)  # install rules, man page, completion, cpack -G DEB

if(FACSRIG_TESTS)
  add_subdirectory(tests)
  add_subdirectory(tests/face)
endif()
if(FACSRIG_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
if(FACSRIG_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
