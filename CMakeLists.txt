cmake_minimum_required(VERSION 3.25)
project(Sulci VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SULCI_WERROR "Treat compiler warnings as errors" OFF)
option(SULCI_NATIVE "Tune for the building machine's instruction set (-march=native)" ON)
option(SULCI_BUILD_TESTS "Build the GoogleTest suite" ON)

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
if(SULCI_NATIVE)
  add_compile_options(-march=native)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED CONFIG)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(STB REQUIRED stb)

add_subdirectory(sim)
add_subdirectory(render)
add_subdirectory(app)

if(SULCI_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
