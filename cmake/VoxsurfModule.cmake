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
