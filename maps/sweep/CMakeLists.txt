# Sweeps of runs: sweep files, the point pool (here or over MPI ranks), sweep.json and sweep.csv,
# the accuracy study's ladder.
add_library(rheomap_sweep STATIC accuracy_ladder.cpp refined_plane.cpp refined_sweep.cpp replica_set.cpp sweep_manifest.cpp sweep_mpi.cpp sweep_pool.cpp sweep_run.cpp sweep_spec.cpp
            sweep_table.cpp)
target_link_libraries(rheomap_sweep PUBLIC rheomap_analysis)
target_link_libraries(rheomap_sweep PRIVATE MPI::MPI_C)
