cmake_minimum_required(VERSION 3.20)
project(rheomap VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# -fno-math-errno: sqrt need not set errno, so it stays one instruction and loops around it
# can be optimised; the values are the same. -ffp-contract=off: no fused multiply-adds, so every
# instruction set gives the same numbers.
# The instruction set: x86-64-v3 (AVX2) where the building machine has it, for 2-4 doubles per
# vector instruction; else x86-64-v2, which runs on any x86-64 of the last 15 years.
include(CheckCXXSourceRuns)
check_cxx_source_runs("int main() { __builtin_cpu_init(); return __builtin_cpu_supports(\"avx2\") && __builtin_cpu_supports(\"fma\") && __builtin_cpu_supports(\"bmi2\") ? 0 : 1; }" RHEOMAP_HAS_AVX2)
if(RHEOMAP_HAS_AVX2)
  set(RHEOMAP_ARCH "x86-64-v3" CACHE STRING "Instruction set (-march)")
else()
  set(RHEOMAP_ARCH "x86-64-v2" CACHE STRING "Instruction set (-march)")
endif()
message(STATUS "rheomap: -march=${RHEOMAP_ARCH}")
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
# In every build type (the sanitized ones too): they compute the numbers the release computes.
add_compile_options(-Wall -Wextra -march=${RHEOMAP_ARCH} -ffp-contract=off -fno-math-errno)

option(RHEOMAP_TESTS "Build the test suite" ON)
option(RHEOMAP_BENCH "Build the benchmarks" ON)
# clang only: the fuzz targets link libFuzzer (scripts/sanitize and scripts/fuzz build this in build-asan/).
option(RHEOMAP_FUZZ "Build the fuzz targets for libFuzzer" OFF)

# Debian's libvtk9-dev pulls the OpenMPI HDF5; the serial one is what we link.
set(HDF5_PREFER_PARALLEL OFF)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(toml11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
# Threads within one big run: the force loop, kick and drift.
find_package(OpenMP REQUIRED COMPONENTS CXX)
# Sweeps over MPI ranks: mpirun -n N rheomap sweep ...
find_package(MPI REQUIRED COMPONENTS C)

find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel CommonColor FiltersSources FiltersCore FiltersModeling
             RenderingCore RenderingOpenGL2 RenderingAnnotation RenderingFreeType IOImage)

add_subdirectory(sim)
add_subdirectory(render)
add_subdirectory(maps)
add_subdirectory(app)

if(RHEOMAP_TESTS AND EXISTS ${CMAKE_SOURCE_DIR}/tests/CMakeLists.txt)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(RHEOMAP_BENCH AND EXISTS ${CMAKE_SOURCE_DIR}/bench/CMakeLists.txt)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
