cmake_minimum_required(VERSION 3.22)
# C is enabled because Debian's VTK/HDF5 CMake packages look for MPI's C interface.
project(regolith VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# Reproducible numbers: the same binary flags on every x86-64-v3 machine, no fast-math,
# no FMA contraction, so reference tables can be diffed exactly in CI.
option(REGOLITH_NATIVE "Tune for the build machine (-march=native); results may differ between machines" OFF)
if(REGOLITH_NATIVE)
  set(REGOLITH_ARCH_FLAGS -march=native)
else()
  set(REGOLITH_ARCH_FLAGS -march=x86-64-v3)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
add_compile_options(${REGOLITH_ARCH_FLAGS} -ffp-contract=off -fno-fast-math -Wall -Wextra)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(HDF5 REQUIRED COMPONENTS C CXX)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(hwy REQUIRED)  # Google Highway: the SIMD pair kernel (core/pair_forces.cpp)
find_package(Boost 1.74 REQUIRED)  # header-only: Boost.Math (Student t)
find_package(GTest REQUIRED)
# Debian's VTK package links VTK::mpi against MPI::MPI_C, so MPI must be found first.
find_package(MPI COMPONENTS C)
# The rendering and chart modules are for analysis/ (off-screen PNG); none of them pulls in
# VTK's HDF5, which would redo HDF5 detection and break the serial HDF5 C++ link.
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel CommonExecutionModel IOXML IOXMLParser
  CommonColor FiltersCore FiltersGeneral FiltersSources ImagingCore IOImage RenderingCore
  RenderingOpenGL2 RenderingFreeType RenderingAnnotation RenderingContext2D
  RenderingContextOpenGL2 InteractionStyle ChartsCore ViewsContext2D)

# Provenance: version, commit and flags compiled into the binary.
string(JOIN " " REGOLITH_FLAGS_STRING ${CMAKE_CXX_FLAGS_RELEASE} ${REGOLITH_ARCH_FLAGS} -ffp-contract=off)
configure_file(core/build_info.cpp.in ${CMAKE_BINARY_DIR}/generated/build_info_static.cpp @ONLY)
add_custom_target(git_describe
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${CMAKE_BINARY_DIR}/generated/git_info.hpp
          -P ${CMAKE_SOURCE_DIR}/cmake/git_info.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/git_info.hpp)

add_subdirectory(core)
add_subdirectory(tables)
add_subdirectory(studies)
add_subdirectory(analysis)
add_subdirectory(cli)

enable_testing()
add_subdirectory(tests)
