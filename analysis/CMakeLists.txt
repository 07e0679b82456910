# The analysis library. It reads particle snapshots only and never includes solver internals.
file(GLOB_RECURSE ANALYSIS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sphfrac_analysis ${ANALYSIS_SOURCES})
target_include_directories(sphfrac_analysis PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sphfrac_analysis PUBLIC Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json
                      PRIVATE Boost::graph CGAL::CGAL hdf5::hdf5 PkgConfig::PLPLOT tomlplusplus::tomlplusplus)
