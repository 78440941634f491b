# Cross build for aarch64 (arm64) Linux on a Debian x86-64 host, tests run under qemu
# (docs/dem-engine.md, "Portability"):
#
#   cmake -S . -B build-aarch64 -DCMAKE_TOOLCHAIN_FILE=cmake/toolchain-aarch64.cmake -DCMAKE_BUILD_TYPE=Release
#   cmake --build build-aarch64 -j2
#   ctest --test-dir build-aarch64 -j2 --output-on-failure     (unit tests and CLI cases, through qemu)
#
# Needs g++-aarch64-linux-gnu, qemu-user-static and the arm64 libraries (Debian
# multiarch: `dpkg --add-architecture arm64`). Debian's libgsl-dev cannot be installed
# for two architectures at once (it is not Multi-Arch: same; apt would remove the amd64
# one), so GSL comes as the arm64 runtime libraries (libgsl27:arm64,
# libgslcblas0:arm64) with the host's headers, which do not depend on the architecture.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(CMAKE_C_COMPILER aarch64-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++)
# Multiarch: the arm64 libraries and their CMake packages live in /usr/lib/aarch64-linux-gnu.
set(CMAKE_LIBRARY_ARCHITECTURE aarch64-linux-gnu)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)

set(_arm64_lib /usr/lib/aarch64-linux-gnu)
if(EXISTS ${_arm64_lib}/libgsl.so.27 AND NOT EXISTS ${_arm64_lib}/libgsl.so)
  set(GSL_INCLUDE_DIR /usr/include CACHE PATH "GSL headers (architecture independent)")
  set(GSL_LIBRARY ${_arm64_lib}/libgsl.so.27 CACHE FILEPATH "arm64 libgsl")
  set(GSL_CBLAS_LIBRARY ${_arm64_lib}/libgslcblas.so.0 CACHE FILEPATH "arm64 libgslcblas")
endif()

# ctest (and gtest_discover_tests) run the test executables through qemu; the arm64
# dynamic loader and libraries are installed on the host by multiarch.
find_program(VOIDSPAN_QEMU_AARCH64 qemu-aarch64-static qemu-aarch64 REQUIRED)
set(CMAKE_CROSSCOMPILING_EMULATOR ${VOIDSPAN_QEMU_AARCH64})
