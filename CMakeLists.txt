cmake_minimum_required(VERSION 3.25)
project(spectrad VERSION 0.1.0 DESCRIPTION "Spectral radiometry simulator" LANGUAGES CXX)

option(SPECTRAD_BUILD_APPS "Build the spectrad command-line tool" ON)
option(SPECTRAD_BUILD_TESTS "Build the Catch2 test suite" ON)
option(SPECTRAD_BUILD_BENCH "Build the Google Benchmark micro-benchmarks" OFF)
option(SPECTRAD_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(SPECTRAD_NATIVE "Compile for this machine's instruction set (-march=native): wider SIMD, not portable" OFF)
option(SPECTRAD_SANITIZE "Build everything with AddressSanitizer + UndefinedBehaviorSanitizer (make test-sanitize)" OFF)
option(SPECTRAD_FUZZ "Build the libFuzzer targets (clang; make fuzz): everything instrumented for coverage, ASan and UBSan" OFF)
if(SPECTRAD_SANITIZE OR SPECTRAD_FUZZ)
  set(_python_default OFF)  # an instrumented extension needs the sanitizer runtime preloaded into python
else()
  set(_python_default ON)
endif()
option(SPECTRAD_BUILD_PYTHON "Build the Python module (pybind11 + numpy) when Python is found" ${_python_default})
set(SPECTRAD_COLORD_DIR "/usr/share/colord" CACHE PATH
    "Folder of Debian's colord-data CGATS tables (cmf/, illuminant/, ref/), embedded at build time")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# ---- warnings interface target ------------------------------------------------
add_library(spectrad_warnings INTERFACE)
add_library(spectrad::warnings ALIAS spectrad_warnings)
target_compile_options(spectrad_warnings INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
    -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Woverloaded-virtual -Wnull-dereference
    -Wdouble-promotion -Wimplicit-fallthrough>
  # GCC 12 reports std::string copies inlined at -O2 as overlapping memcpy (a false
  # positive: GCC bugs 105329 and 105651, fixed in GCC 13).
  $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-restrict>
  $<$<BOOL:${SPECTRAD_WARNINGS_AS_ERRORS}>:-Werror>)

# FMA only where the code writes it (pbrt builds with the same flag): results do
# not change with the compiler's contraction choices.
add_compile_options($<$<CXX_COMPILER_ID:GNU,Clang>:-ffp-contract=off>)
# Sanitizers: any UB report is an error (no recovery), so a finding fails the test that hit it.
set(SPECTRAD_SAN_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
if(SPECTRAD_SANITIZE OR SPECTRAD_FUZZ)
  if(SPECTRAD_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
      message(FATAL_ERROR "SPECTRAD_FUZZ needs clang (CXX=clang++); libFuzzer is part of compiler-rt")
    endif()
    # Coverage instrumentation for the readers the targets fuzz (lib/CMakeLists.txt lists them);
    # the targets link libFuzzer's main.
  endif()
  add_compile_options(${SPECTRAD_SAN_FLAGS})
  add_link_options(-fsanitize=address,undefined)
endif()
if(SPECTRAD_NATIVE)
  add_compile_options($<$<CXX_COMPILER_ID:GNU,Clang>:-march=native>)
  # The public ABI must not follow the instruction set: Eigen's static alignment stays at
  # SSE2's 16 bytes (lib/CMakeLists.txt exports it; spectrad.pc carries it).
  set(SPECTRAD_PUBLIC_CFLAGS "-DEIGEN_MAX_STATIC_ALIGN_BYTES=16")
else()
  set(SPECTRAD_PUBLIC_CFLAGS "")
endif()

# ---- dependencies (Debian packages; `make deps` installs them) ---------------------
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(PkgConfig REQUIRED)
# Debian's OpenColorIO 2.1 puts its CMake config straight into lib/<triplet>/cmake,
# where find_package() does not look: pkg-config finds it reliably.
pkg_check_modules(OCIO REQUIRED IMPORTED_TARGET OpenColorIO>=2.1)
pkg_check_modules(OPENEXR REQUIRED IMPORTED_TARGET OpenEXR>=3.1)
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng>=1.6)
# Textures are read through OpenImageIO (PNG, JPEG, TIFF, EXR, HDR): no decoder of our own.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO>=2.4)
# Mitsuba 3 scenes are XML (scene/import): pugixml reads them, with offsets for line numbers.
pkg_check_modules(PUGIXML REQUIRED IMPORTED_TARGET pugixml>=1.11)
# Embree 3 (Debian libembree-dev) traverses large scenes behind geometry/bvh.h (BvhBackend) and is
# the bench's reference for ray casting; without it the library's own BVH does everything.
option(SPECTRAD_EMBREE "Use Embree 3 when it is found" ON)
set(SPECTRAD_HAVE_EMBREE OFF)
if(SPECTRAD_EMBREE)
  find_package(embree 3 QUIET CONFIG)
  if(embree_FOUND)
    set(SPECTRAD_HAVE_EMBREE ON)
  else()
    message(WARNING "Embree 3 not found (Debian libembree-dev; make deps installs it): the library's own BVH "
                    "traverses every scene and spectrad bench's embree section is skipped")
  endif()
endif()
if(SPECTRAD_HAVE_EMBREE)
  set(SPECTRAD_PC_EXTRA_LIBS "-lembree3")
else()
  set(SPECTRAD_PC_EXTRA_LIBS "")
endif()

add_subdirectory(lib)
if(SPECTRAD_BUILD_APPS)
  find_package(CLI11 2.1 REQUIRED)
  # The CLI's PNG plots: the SVG rendered by librsvg onto a cairo surface.
  pkg_check_modules(RSVG REQUIRED IMPORTED_TARGET librsvg-2.0>=2.52 cairo>=1.16)
  add_subdirectory(apps)
endif()
if(SPECTRAD_BUILD_PYTHON)
  # Debian's interpreter, whose python3-* packages `make deps` installs (a pyenv or venv python
  # first on PATH lacks them); -DPython3_EXECUTABLE=... picks another.
  if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
  endif()
  find_package(Python3 3.9 COMPONENTS Interpreter Development.Module)
  find_package(pybind11 2.6 CONFIG)
  if(Python3_FOUND AND pybind11_FOUND)
    add_subdirectory(python)
    set(SPECTRAD_HAVE_PYTHON ON)
  else()
    message(WARNING "spectrad: the Python module is not built (Python3 development files or pybind11 "
                    "missing: make deps installs python3-dev and pybind11-dev)")
  endif()
endif()
if(SPECTRAD_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
add_subdirectory(tests/fuzz)
if(SPECTRAD_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

# ---- install + exported package --------------------------------------------------
install(EXPORT spectradTargets NAMESPACE spectrad:: FILE spectradTargets.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/spectrad)
configure_package_config_file(cmake/spectradConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/spectradConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/spectrad)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/spectradConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/spectradConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/spectradConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/spectrad)
install(DIRECTORY spectra/ DESTINATION ${CMAKE_INSTALL_DATADIR}/spectrad/spectra)
# The pkg-config file beside the CMake package (tests/consumer builds against both).
file(RELATIVE_PATH SPECTRAD_PC_RELATIVE_PREFIX "/root/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/root")
string(REGEX REPLACE "/$" "" SPECTRAD_PC_RELATIVE_PREFIX "${SPECTRAD_PC_RELATIVE_PREFIX}")
configure_file(cmake/spectrad.pc.in ${CMAKE_CURRENT_BINARY_DIR}/spectrad.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/spectrad.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
