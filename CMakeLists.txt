cmake_minimum_required(VERSION 3.25)
project(voxsurf VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(VOXSURF_BUILD_TESTS "Build the GoogleTest suites" ON)
option(VOXSURF_BUILD_BENCHMARKS "Build the benchmarks" ON)
# VOXSURF_SANITIZE: sanitizers for every target, as -fsanitize takes them (ON = address,undefined);
# UBSan never recovers, so a finding fails the test that hit it (docs/sanitizers.md).
set(VOXSURF_SANITIZE "OFF" CACHE STRING "Sanitizers, e.g. address,undefined (ON = address,undefined; OFF = none)")
option(VOXSURF_FUZZ "Build the libFuzzer targets in fuzz/ (clang; every library instrumented)" OFF)

include(cmake/VoxsurfModule.cmake)

# Minimum versions: what Debian 12 ships (.ci/install-deps.sh), the oldest the code is built with.
find_package(TBB 2021.8 REQUIRED)
find_package(OpenEXR 3.1 REQUIRED)
find_package(Imath 3.1 REQUIRED)
find_package(yaml-cpp 0.7 REQUIRED)
find_package(PNG 1.6 REQUIRED)
find_package(ZLIB 1.2 REQUIRED)
# OpenMesh installs no version file, so find_package cannot check one; its header can.
find_package(OpenMesh REQUIRED)
voxsurf_require_openmesh(9.0)
# OpenVDB installs a find module (FindOpenVDB.cmake), not a config package, under its library
# directory: <prefix>/lib/<multiarch>/cmake/OpenVDB on Debian, lib64/ or lib/ elsewhere.
find_path(VOXSURF_OPENVDB_MODULE_DIR FindOpenVDB.cmake
  PATH_SUFFIXES lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/OpenVDB lib64/cmake/OpenVDB lib/cmake/OpenVDB
  DOC "Directory holding OpenVDB's FindOpenVDB.cmake")
if(VOXSURF_OPENVDB_MODULE_DIR)
  list(APPEND CMAKE_MODULE_PATH ${VOXSURF_OPENVDB_MODULE_DIR})
endif()
find_package(OpenVDB 10.0 REQUIRED)
find_package(CLI11 2.1 REQUIRED)
# The .vtr codecs VTK's writer offers beside zlib (Debian liblz4-dev, liblzma-dev).
find_package(LibLZMA REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)
# Cairo draws the legends, labels, path plots and contact sheets of the PNG previews (imageio).
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo>=1.16)
if(VOXSURF_BUILD_TESTS)
  # Found once, before any directory that adds tests (pipeline/, examples/).
  find_package(GTest 1.12 REQUIRED)
  include(GoogleTest)
  enable_testing()
endif()

# Warnings as an INTERFACE target so every module and test shares them.
add_library(voxsurf_warnings INTERFACE)
target_compile_options(voxsurf_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wno-unused-parameter)
# Sanitizers. The fuzz targets need ASan + UBSan too, so VOXSURF_FUZZ implies them; one clang
# build with VOXSURF_FUZZ=ON and the tests on serves both the fuzz runs and the sanitized test
# suite (.ci/run, docs/sanitizers.md).
set(voxsurf_sanitizers "")
if(VOXSURF_SANITIZE STREQUAL "ON")
  set(voxsurf_sanitizers "address,undefined")
elseif(VOXSURF_SANITIZE)
  set(voxsurf_sanitizers "${VOXSURF_SANITIZE}")
endif()
if(VOXSURF_FUZZ AND NOT voxsurf_sanitizers)
  set(voxsurf_sanitizers "address,undefined")
endif()
if(VOXSURF_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "VOXSURF_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  target_compile_options(voxsurf_warnings INTERFACE -fsanitize=fuzzer-no-link)
endif()
if(voxsurf_sanitizers)
  # Alignment reports recoverable so that .ci/ubsan.supp can suppress the one in oneTBB's headers
  # (a suppression needs a recoverable check); with halt_on_error=1 any other one still stops.
  target_compile_options(voxsurf_warnings INTERFACE -fsanitize=${voxsurf_sanitizers}
                                                    -fno-sanitize-recover=undefined -fsanitize-recover=alignment
                                                    -fno-omit-frame-pointer)
  target_link_options(voxsurf_warnings INTERFACE -fsanitize=${voxsurf_sanitizers})
endif()

# Modules in data-flow order. Each is src/<name>/ (one static library) with its tests in
# tests/<name>/ (one GoogleTest executable), so a module builds and tests on its own.
# Each module lists the modules and libraries its own sources include (surface stores
# shading's Material per object; imageio's ExrWriter.h uses Imath matrices).
voxsurf_module(base)
voxsurf_module(lattice   DEPS voxsurf::base)
voxsurf_module(field     DEPS voxsurf::lattice TBB::tbb)
voxsurf_module(shading   DEPS voxsurf::base)
voxsurf_module(surface   DEPS voxsurf::lattice voxsurf::shading TBB::tbb)
voxsurf_module(render    DEPS voxsurf::field voxsurf::surface voxsurf::shading TBB::tbb)
voxsurf_module(volumeio  DEPS voxsurf::field ZLIB::ZLIB LibLZMA::LibLZMA PkgConfig::LZ4)
voxsurf_module(vdb       DEPS voxsurf::field OpenVDB::openvdb)
voxsurf_module(meshio    DEPS voxsurf::surface OpenMeshCore)
voxsurf_module(imageio   DEPS voxsurf::base OpenEXR::OpenEXR Imath::Imath PNG::PNG PkgConfig::CAIRO)
voxsurf_module(scene     DEPS voxsurf::render voxsurf::volumeio voxsurf::vdb voxsurf::meshio voxsurf::imageio yaml-cpp)
# Presets: the source tree's configs/ is the last place a preset name is looked up
# (scene/ConfigSearch.h); the build copies it beside the voxsurf binary, and install puts it in
# share/voxsurf/configs.
target_compile_definitions(voxsurf_scene PRIVATE VOXSURF_SOURCE_CONFIGS_DIR="${PROJECT_SOURCE_DIR}/configs")
add_custom_target(voxsurf_configs ALL
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${PROJECT_SOURCE_DIR}/configs ${CMAKE_BINARY_DIR}/configs
  COMMENT "Copying configs/ into the build tree")

# The version `voxsurf --version` prints, from project(VERSION).
configure_file(cmake/Version.h.in ${CMAKE_BINARY_DIR}/generated/cli/Version.h @ONLY)

file(GLOB voxsurf_cli_sources CONFIGURE_DEPENDS src/cli/*.cpp)
add_executable(voxsurf ${voxsurf_cli_sources})
target_include_directories(voxsurf PRIVATE src ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(voxsurf PRIVATE voxsurf::scene voxsurf::pipeline CLI11::CLI11 voxsurf_warnings)
set_target_properties(voxsurf PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
add_dependencies(voxsurf voxsurf_configs)
include(GNUInstallDirs)
install(TARGETS voxsurf RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY configs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/voxsurf/configs)

if(VOXSURF_BUILD_TESTS)
  add_subdirectory(tests/support)
endif()
if(VOXSURF_BUILD_TESTS OR VOXSURF_BUILD_BENCHMARKS)
  add_subdirectory(tests/reference)  # the independent reference integrator (tests and bench)
endif()
add_subdirectory(pipeline)
add_subdirectory(examples)

if(VOXSURF_BUILD_TESTS)
  voxsurf_module_tests(base)
  voxsurf_module_tests(lattice)
  voxsurf_module_tests(field)
  voxsurf_module_tests(surface)
  voxsurf_module_tests(shading)
  voxsurf_module_tests(render LIBS voxsurf_reference)
  voxsurf_module_tests(volumeio)
  # Files written by VTK itself (tests/data/vtr/make_vtk_fixtures.py).
  target_compile_definitions(voxsurf_volumeio_tests PRIVATE VOXSURF_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
  voxsurf_module_tests(vdb LIBS voxsurf::render)  # renders through the core
  voxsurf_module_tests(meshio)
  voxsurf_module_tests(imageio)
  voxsurf_module_tests(scene)
  voxsurf_module_tests(pipeline)
  add_subdirectory(tests/cli)
  add_subdirectory(tests/farm)
endif()

if(VOXSURF_FUZZ)
  add_subdirectory(fuzz)
endif()
if(VOXSURF_BUILD_BENCHMARKS)
  find_package(benchmark 1.7 QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  endif()
endif()
