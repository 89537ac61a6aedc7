# One run's analysis: coarse-grained fields, damping, order parameters, phase rules, the accuracy
# comparison; the records of summary.json and fields.h5.
add_library(rheomap_analysis STATIC
  accuracy.cpp analyse_folder.cpp body_order.cpp cg_fields.cpp damping.cpp fields_file.cpp host_response.cpp json_file.cpp phase.cpp
  phase_classifier.cpp
  replica_pool.cpp roll_modes.cpp run_analysis.cpp run_summary.cpp surface_waves.cpp)
target_link_libraries(rheomap_analysis PUBLIC rheomap_sim nlohmann_json::nlohmann_json)
