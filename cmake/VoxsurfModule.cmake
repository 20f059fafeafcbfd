# voxsurf_module(NAME DEPS ...): static library voxsurf_NAME (alias voxsurf::NAME) from
# src/NAME/*.cpp; headers are included as "NAME/Header.h" relative to src/.
function(voxsurf_module name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${name}/*.cpp)
  if(sources)
    add_library(voxsurf_${name} STATIC ${sources})
    target_include_directories(voxsurf_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
    target_link_libraries(voxsurf_${name} PUBLIC ${ARG_DEPS} PRIVATE voxsurf_warnings)
  else()
    add_library(voxsurf_${name} INTERFACE)
    target_include_directories(voxsurf_${name} INTERFACE ${PROJECT_SOURCE_DIR}/src)
    target_link_libraries(voxsurf_${name} INTERFACE ${ARG_DEPS})
  endif()
  add_library(voxsurf::${name} ALIAS voxsurf_${name})
endfunction()

# voxsurf_tests(NAME DIR dir LIBS ... [LABEL label]): GoogleTest executable voxsurf_NAME_tests
# from DIR/*.cpp, linked with LIBS and the shared test support (tests/support), its tests
# labelled LABEL (default NAME). Nothing when DIR has no sources.
function(voxsurf_tests name)
  cmake_parse_arguments(ARG "" "DIR;LABEL" "LIBS" ${ARGN})
  if(NOT ARG_LABEL)
    set(ARG_LABEL ${name})
  endif()
  file(GLOB sources CONFIGURE_DEPENDS ${ARG_DIR}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(voxsurf_${name}_tests ${sources})
  target_include_directories(voxsurf_${name}_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(voxsurf_${name}_tests PRIVATE ${ARG_LIBS} voxsurf_test_support voxsurf_warnings
                                                      GTest::gtest_main)
  gtest_discover_tests(voxsurf_${name}_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${ARG_LABEL})
endfunction()

# voxsurf_module_tests(NAME [LIBS ...]): voxsurf_tests of tests/NAME/*.cpp against voxsurf::NAME.
function(voxsurf_module_tests name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  voxsurf_tests(${name} DIR ${PROJECT_SOURCE_DIR}/tests/${name} LIBS voxsurf::${name} ${ARG_LIBS})
endfunction()

# voxsurf_require_openmesh(MIN): fails unless the OpenMesh found is at least MIN (major.minor).
# OpenMesh installs no CMake version file; its config.h defines OM_VERSION as 0xVMMmm.
function(voxsurf_require_openmesh min)
  get_target_property(dirs OpenMeshCore INTERFACE_INCLUDE_DIRECTORIES)
  find_file(VOXSURF_OPENMESH_CONFIG_H OpenMesh/Core/System/config.h PATHS ${dirs} NO_DEFAULT_PATH)
  if(VOXSURF_OPENMESH_CONFIG_H)
    file(STRINGS ${VOXSURF_OPENMESH_CONFIG_H} line REGEX "^#define OM_VERSION 0x[0-9a-fA-F]+")
  endif()
  if(NOT line MATCHES "0x([0-9a-fA-F]+)")
    message(FATAL_ERROR "OpenMesh: cannot read OM_VERSION from OpenMesh/Core/System/config.h in ${dirs}")
  endif()
  math(EXPR major "(0x${CMAKE_MATCH_1} & 0xf0000) >> 16")
  math(EXPR minor "(0x${CMAKE_MATCH_1} & 0x0ff00) >> 8")
  if("${major}.${minor}" VERSION_LESS min)
    message(FATAL_ERROR "OpenMesh ${major}.${minor} found, ${min} or newer is required")
  endif()
  message(STATUS "Found OpenMesh ${major}.${minor}")
endfunction()
