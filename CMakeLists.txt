cmake_minimum_required(VERSION 3.20)
project(voidspan VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(VOIDSPAN_WERROR "Treat warnings as errors (CI)" OFF)
option(VOIDSPAN_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(VOIDSPAN_BUILD_TESTS "Build the GoogleTest suite" ON)
option(VOIDSPAN_BUILD_BENCH "Build the benchmarks in bench/" ON)
option(VOIDSPAN_FUZZ "Build the libFuzzer targets of the config readers (clang; docs/robustness.md)" OFF)

# What the build assumes about the CPU (`voidspan --version` says it too): no -march, so
# the compiler's baseline for the target; on x86-64 the contact kernels are also compiled
# as AVX-512 / AVX2 clones that the CPU picks from at load time (dem_fem/model/simd_clones.h,
# which also needs GCC or Clang and ELF). Other CPUs run the baseline code.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$" AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set(VOIDSPAN_SIMD_CLONES_DEFAULT ON)
else()
  set(VOIDSPAN_SIMD_CLONES_DEFAULT OFF)
endif()
option(VOIDSPAN_SIMD_CLONES "Compile the contact kernels as x86-64 AVX-512/AVX2/baseline clones" ${VOIDSPAN_SIMD_CLONES_DEFAULT})
if(VOIDSPAN_SIMD_CLONES)
  set(VOIDSPAN_CPU_NOTE "SIMD clones avx512f, avx2, default (picked at load time)")
else()
  set(VOIDSPAN_CPU_NOTE "no SIMD clones (baseline code only)")
endif()
set(VOIDSPAN_ISA_NOTE "no -march (the compiler's baseline ISA)")
if(CMAKE_CXX_FLAGS MATCHES "-m(arch|cpu)=[^ ]+")
  set(VOIDSPAN_ISA_NOTE "${CMAKE_MATCH_0} from CMAKE_CXX_FLAGS")
endif()
message(STATUS "voidspan: target ${CMAKE_SYSTEM_PROCESSOR}, ${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}, "
               "${VOIDSPAN_ISA_NOTE}; ${VOIDSPAN_CPU_NOTE}")

# Project-wide warning and sanitizer flags, applied through one interface target so
# that third-party headers are not affected.
add_library(voidspan_warnings INTERFACE)
target_compile_options(voidspan_warnings INTERFACE -Wall -Wextra -Wpedantic
                       $<$<BOOL:${VOIDSPAN_WERROR}>:-Werror>)
if(VOIDSPAN_SANITIZE)
  # GCC leaves float-cast-overflow out of "undefined" (clang has it): a double beyond an
  # integer's range converted to that integer, which config values such as 1e300 steps
  # have reached (docs/robustness.md). It is recoverable: the malformed-config test
  # fails on its "runtime error:" report (halt_on_error), while the unit tests, not yet
  # run with it on the code merged since, report it without stopping.
  target_compile_options(voidspan_warnings INTERFACE -fsanitize=address,undefined,float-cast-overflow
                         -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(voidspan_warnings INTERFACE -fsanitize=address,undefined,float-cast-overflow)
endif()
if(VOIDSPAN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "VOIDSPAN_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Coverage for libFuzzer in every library the readers use, with ASan and UBSan; the
  # fuzz targets themselves link -fsanitize=fuzzer (tests/fuzz/CMakeLists.txt).
  target_compile_options(voidspan_warnings INTERFACE -fsanitize=fuzzer-no-link,address,undefined
                         -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(voidspan_warnings INTERFACE -fsanitize=address,undefined)
  # clang 14 rejects target_clones on function templates (dem_fem/contacts/simd_clones.h);
  # the fuzz targets do not care which vector width the engine runs at.
  target_compile_definitions(voidspan_warnings INTERFACE VOIDSPAN_NO_SIMD_CLONES)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(GSL REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(NLopt REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
# Optional: the calibrator's MPI evaluator (calibration/mpi_evaluator.h).
find_package(MPI COMPONENTS CXX)
option(VOIDSPAN_MPI "Build the MPI evaluator of the calibrator" ${MPI_CXX_FOUND})
if(VOIDSPAN_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "VOIDSPAN_MPI is ON but no MPI C++ library was found (Debian: libopenmpi-dev)")
endif()

add_subdirectory(analytical)
add_subdirectory(dem_fem)
add_subdirectory(calibration)
add_subdirectory(cli)

if(VOIDSPAN_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()
if(VOIDSPAN_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(VOIDSPAN_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
