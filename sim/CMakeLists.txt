# The DEM kernel: scenes, fill, contact law, neighbour list, integration, the run loop and the
# statistics of its per-cycle series, run.h5, checkpoints. No VTK.
add_library(rheomap_sim STATIC
  checkpoint.cpp contact_law.cpp cycle_books.cpp cycle_statistics.cpp run_control.cpp energy_watch.cpp fill.cpp fill_cache.cpp frame_recorder.cpp host.cpp h5.cpp material.cpp neighbour_list.cpp particles.cpp run.cpp run_checks.cpp run_file.cpp run_reader.cpp
  warm_start.cpp
  harmonic_fit.cpp scene_loader.cpp scene_schema.cpp setup.cpp stiffness_raise.cpp system.cpp time_step.cpp toml_text.cpp)
target_include_directories(rheomap_sim PUBLIC ${PROJECT_SOURCE_DIR} ${HDF5_INCLUDE_DIRS})
target_link_libraries(rheomap_sim PUBLIC ${HDF5_C_LIBRARIES} Eigen3::Eigen toml11::toml11 OpenMP::OpenMP_CXX)
