# The report pages: one self-contained HTML page for a run or a sweep, its pictures inside it.
add_library(rheomap_report STATIC html.cpp run_report.cpp sweep_report.cpp report.cpp)
target_link_libraries(rheomap_report PUBLIC rheomap_figures)
target_include_directories(rheomap_report PUBLIC ${PROJECT_SOURCE_DIR})
