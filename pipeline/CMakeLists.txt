# Animation frame pipeline: static library voxsurf_pipeline (alias voxsurf::pipeline) from
# pipeline/*.cpp. Headers are included as "pipeline/Header.h" relative to the project root; the
# core headers ("render/Camera.h", "base/Error.h") come with voxsurf::scene. Its tests
# (tests/pipeline) are added by the top level with voxsurf_module_tests like every module's.
file(GLOB voxsurf_pipeline_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(voxsurf_pipeline STATIC ${voxsurf_pipeline_sources})
target_include_directories(voxsurf_pipeline PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(voxsurf_pipeline PUBLIC voxsurf::scene voxsurf::vdb TBB::tbb PRIVATE voxsurf_warnings)
add_library(voxsurf::pipeline ALIAS voxsurf_pipeline)
