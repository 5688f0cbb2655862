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
option(FACSRIG_TESTS "Build tests" ON)

add_compile_options(-Wall -Wextra -Wpedantic)
if(FACSRIG_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(nlohmann_json 3.10 REQUIRED)
find_package(glm REQUIRED)
find_package(PkgConfig REQUIRED)

# Where the bundled assets live, so binaries find them from the build tree and when installed.
set(FACSRIG_SOURCE_ASSETS "${CMAKE_CURRENT_SOURCE_DIR}/assets")

add_subdirectory(src/core)
add_subdirectory(src/net)
add_subdirectory(src/app)

if(FACSRIG_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(FACSRIG_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
if(FACSRIG_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
