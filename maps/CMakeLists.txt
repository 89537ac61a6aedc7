add_library(rheomap_maps STATIC cg_fields.cpp damping.cpp phase_classifier.cpp run_analysis.cpp accuracy.cpp roll_modes.cpp surface_waves.cpp sweep_spec.cpp sweep_pool.cpp
            sweep_mpi.cpp)
target_include_directories(rheomap_maps PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rheomap_maps PUBLIC rheomap_sim)
target_link_libraries(rheomap_maps PRIVATE MPI::MPI_C)
