cmake_minimum_required(VERSION 3.25)
project(uwblast VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(UWBLAST_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(UWBLAST_BUILD_TESTS "Build the tests" ON)
option(UWBLAST_BUILD_BENCH "Build the benchmarks" ON)
option(UWBLAST_FUZZ "Build the case loader's libFuzzer target (clang; with ASan and UBSan)" OFF)

option(UWBLAST_NATIVE "Tune for the build machine's CPU (-march=native); OFF for portable binaries" ON)

add_compile_options(-Wall -Wextra)
# sqrt of a negative number never has to set errno here (nothing reads errno): lets the
# compiler emit a bare sqrt instruction in the contact and flux loops (~5 % of a DEM step).
add_compile_options(-fno-math-errno)
if(UWBLAST_NATIVE)
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-march=native UWBLAST_HAS_MARCH_NATIVE)
  if(UWBLAST_HAS_MARCH_NATIVE)
    add_compile_options(-march=native)
  endif()
endif()
if(UWBLAST_SANITIZE)
  # UBSan without its null and alignment checks, which guard every access and doubled the
  # sanitized build's compile time (an app unity batch: 39 s, 24 s without, 18 s ASan alone):
  # ASan reports a null dereference with its stack, and x86 loads at any alignment (the code
  # does no type punning). Overflow, shift, bounds, float-cast, enum, bool, vptr, return stay.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=null,alignment
                      -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  # GCC 12 reports maybe-uninitialized inside std::function/std::variant only when the
  # sanitizers instrument them (false positives; the Release build checks that warning).
  add_compile_options(-Wno-maybe-uninitialized)
  add_link_options(-fsanitize=address,undefined)
endif()

if(UWBLAST_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "UWBLAST_FUZZ needs clang (libFuzzer): CXX=clang++-14 CC=clang-14")
  endif()
  # Coverage for libFuzzer in every library; the target itself links the fuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
# Checkpoints: HDF5, the Open MPI build (one file from every rank once runs are distributed).
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5-openmpi)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
find_package(MPI REQUIRED COMPONENTS C CXX)
find_library(HYPRE_LIBRARY NAMES HYPRE REQUIRED)
find_path(HYPRE_INCLUDE_DIR HYPRE.h PATH_SUFFIXES hypre REQUIRED)
add_library(hypre::hypre INTERFACE IMPORTED)
target_link_libraries(hypre::hypre INTERFACE ${HYPRE_LIBRARY} MPI::MPI_C)
target_include_directories(hypre::hypre INTERFACE ${HYPRE_INCLUDE_DIR})

set(UWBLAST_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
configure_file(cmake/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/uwblast/version.hpp)

if(UWBLAST_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

# Libraries, bottom-up: core <- dem, fluid <- coupling <- scenario, analysis <- app.
add_subdirectory(src)
add_subdirectory(app)
if(UWBLAST_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(UWBLAST_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(UWBLAST_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
