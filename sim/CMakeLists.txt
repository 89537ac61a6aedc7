add_library(rheomap_sim STATIC
  checkpoint.cpp contact_law.cpp fill.cpp h5.cpp material.cpp neighbour_list.cpp particles.cpp run.cpp run_file.cpp run_reader.cpp
  scene_loader.cpp scene_schema.cpp setup.cpp system.cpp time_step.cpp)
target_include_directories(rheomap_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${HDF5_INCLUDE_DIRS})
target_link_libraries(rheomap_sim PUBLIC ${HDF5_C_LIBRARIES} Eigen3::Eigen toml11::toml11 OpenMP::OpenMP_CXX)
