# voxsurf_reference: the independent reference integrator (ReferenceIntegrator.h) the tests
# and the bench check the renderer's error against. Shares no sampling code with src/render.
add_library(voxsurf_reference STATIC ReferenceIntegrator.cpp)
target_include_directories(voxsurf_reference PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(voxsurf_reference PUBLIC voxsurf::render TBB::tbb PRIVATE voxsurf_warnings)
