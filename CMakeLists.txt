cmake_minimum_required(VERSION 3.22)
project(retarget2d VERSION 0.1.0 LANGUAGES CXX)

# Release by default: the solver and the mesher are the product's hot paths.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(RETARGET2D_BUILD_TESTS "Build the tests and benchmarks" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio)
find_package(OpenMesh REQUIRED)
find_package(CGAL REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(GIF REQUIRED IMPORTED_TARGET libgif)
find_package(PNG 1.6 REQUIRED) # read directly: OpenCV lets libpng print its warnings
# The Python module (core/python) and its tests run on Debian's interpreter, the one python3-numpy and
# pybind11-dev serve (a pyenv or venv python3 earlier on PATH may lack both).
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python 3 COMPONENTS Interpreter Development.Module Development.Embed REQUIRED)
find_package(pybind11 CONFIG REQUIRED)


# Warnings on everywhere, as errors nowhere: a new compiler's new warning must not break a user's build.
add_library(retarget2d_warnings INTERFACE)
# OpenMesh's property arrays push default-constructed (uninitialised) vectors, which GCC 12 reports from
# inside libstdc++ on every file that grows a mesh; the values are always overwritten before use.
target_compile_options(retarget2d_warnings INTERFACE -Wall -Wextra -Wpedantic -Wno-maybe-uninitialized)

add_subdirectory(core)
add_subdirectory(viewer)

if(RETARGET2D_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
