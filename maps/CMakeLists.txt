# The rheology mapping, in the layer order: analysis of a run, sweeps of runs, figures of both, report pages.
add_subdirectory(analysis)
add_subdirectory(sweep)
add_subdirectory(figures)
add_subdirectory(report)
