cmake_minimum_required(VERSION 3.25)
project(Sulci VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SULCI_WERROR "Treat compiler warnings as errors" OFF)
option(SULCI_NATIVE "Tune for the building machine's instruction set (-march=native)" ON)
option(SULCI_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SULCI_FUZZ "Build only the sim library and its libFuzzer targets (clang)" OFF)
option(SULCI_THREAD_TEST_ONLY "Build only the thread hand-off test (for ThreadSanitizer)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Warnings for every target of the project; errors where CI asks for them.
add_library(sulci_warnings INTERFACE)
target_compile_options(sulci_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                                -Wno-sign-conversion)
if(SULCI_WERROR)
  target_compile_options(sulci_warnings INTERFACE -Werror)
endif()

# One instruction set for every translation unit: Eigen's fixed-size types
# change alignment with AVX, so mixing flags across targets would break the ABI.
# AVX-512 stays off: measured here, code built with it makes every later
# libm call (log, pow in the energy pass) several times slower.
if(SULCI_NATIVE)
  add_compile_options(-march=native)
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-mno-avx512f SULCI_HAS_NO_AVX512)
  if(SULCI_HAS_NO_AVX512)
    add_compile_options(-mno-avx512f)
  endif()
  # Whether this machine has AVX-512 at all (sim/elastic/cube_force_batch.cpp then uses it).
  include(CheckCXXSourceCompiles)
  set(CMAKE_REQUIRED_FLAGS -march=native)
  check_cxx_source_compiles("#ifndef __AVX512F__
#error no AVX-512
#endif
int main() { return 0; }" SULCI_NATIVE_AVX512)
  unset(CMAKE_REQUIRED_FLAGS)
endif()

if(SULCI_THREAD_TEST_ONLY)
  enable_testing()
  find_package(GTest REQUIRED)
  find_package(Threads REQUIRED)
  include(GoogleTest)
  add_executable(thread_handoff_tests tests/app/thread_handoff_test.cpp)
  target_include_directories(thread_handoff_tests PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(thread_handoff_tests PRIVATE GTest::gtest_main Threads::Threads sulci_warnings)
  gtest_discover_tests(thread_handoff_tests DISCOVERY_TIMEOUT 60)
  return()
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(ZLIB REQUIRED)  # compressed binary VTU arrays
find_package(CLI11 REQUIRED CONFIG)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED stb)
if(SULCI_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
  add_subdirectory(common)
  add_subdirectory(sim)
  add_subdirectory(tests/fuzz)
  return()
endif()

pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
find_package(Threads REQUIRED)

add_subdirectory(common)
add_subdirectory(sim)
add_subdirectory(render)
add_subdirectory(app)

if(SULCI_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
