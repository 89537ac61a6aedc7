# Every picture of a run or a sweep: render/ drawing analysis and sweep results.
add_library(rheomap_figures STATIC
  damping_charts.cpp damping_contour_picture.cpp energy_pictures.cpp fields_pictures.cpp frf_picture.cpp montage_picture.cpp phase_map_picture.cpp plane_labels.cpp
  run_pictures.cpp series_pictures.cpp study_picture.cpp sweep_maps.cpp work_precision_picture.cpp)
target_link_libraries(rheomap_figures PUBLIC rheomap_sweep rheomap_analysis rheomap_render)
