# The rheology mapping, in the layer order: analysis of a run, sweeps of runs, figures of both.
add_subdirectory(analysis)
add_subdirectory(sweep)
add_subdirectory(figures)
