cmake_minimum_required(VERSION 3.25)
project(Tether VERSION 0.1.0 LANGUAGES CXX C)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TETHER_BUILD_TESTS "Build the GoogleTest suite" ON)
option(TETHER_BUILD_BENCHMARKS "Build the benchmark programs" ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

include(GNUInstallDirs)
# Fortran only for the Fortran module and its solverdummy (adapters/fortran): optional, so that a
# machine without gfortran still builds everything else (scripts/install-dependencies installs it).
include(CheckLanguage)
check_language(Fortran)
if(CMAKE_Fortran_COMPILER)
  enable_language(Fortran)
  set(TETHER_HAVE_FORTRAN ON)
else()
  message(STATUS "No Fortran compiler: the Fortran module (adapters/fortran) is not built")
  set(TETHER_HAVE_FORTRAN OFF)
endif()
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(LibXml2 REQUIRED)
find_package(MPI REQUIRED COMPONENTS CXX)
find_package(nanoflann REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
# Python bindings (adapters/python): optional, like Fortran. Built for Debian's python3 (the one
# with python3-numpy, which the tests and tutorials run), not a pyenv or venv earlier in PATH.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development)
find_package(pybind11 CONFIG QUIET)
if(pybind11_FOUND AND Python3_Development_FOUND)
  set(TETHER_HAVE_PYTHON ON)
else()
  message(STATUS "No pybind11 or Python headers: the Python module (adapters/python) is not built")
  set(TETHER_HAVE_PYTHON OFF)
endif()
# PETSc is needed by the flow participant; found here so a missing install fails at configure time.
pkg_check_modules(PETSc REQUIRED IMPORTED_TARGET PETSc)

# Warnings on and clean, for our own targets only.
add_library(tether_warnings INTERFACE)
target_compile_options(tether_warnings INTERFACE -Wall -Wextra -Wpedantic)
# GCC 12 at -O2 reports -Wrestrict inside libstdc++'s std::string operator+ for ordinary
# concatenations (GCC bug 105329, a false positive); silence only that one.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(tether_warnings INTERFACE -Wno-restrict)
endif()

add_subdirectory(precice-config-schema)
add_subdirectory(coupling-lib)
add_subdirectory(participants)
add_subdirectory(adapters)
add_subdirectory(tutorials)
if(TETHER_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
  add_subdirectory(tools/flutter) # its checks live beside the package
endif()
if(TETHER_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(benchmarks)
endif()
