# The tests mirror the libraries; each binary links only the layer it tests (and render/ where it
# looks at the pictures a command drew).
include(GoogleTest)
# Seconds a test may take; the sanitized builds (scripts/sanitized_build.sh) run 10-30 x slower.
set(RHEOMAP_TEST_TIMEOUT 1200 CACHE STRING "ctest's limit on each test, in seconds")

# rheomap_test(folder/name LIBRARIES...)
function(rheomap_test path)
  get_filename_component(name ${path} NAME)
  add_executable(${name} ${path}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE RHEOMAP_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                             RHEOMAP_BINARY="$<TARGET_FILE:rheomap>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${RHEOMAP_TEST_TIMEOUT})
endfunction()

rheomap_test(sim/collision_test rheomap_sim)
rheomap_test(sim/contact_batch_test rheomap_sim)
rheomap_test(sim/energy_test rheomap_sim)
rheomap_test(sim/friction_test rheomap_sim)
rheomap_test(sim/paper_scene_test rheomap_sim)
rheomap_test(sim/threads_test rheomap_sim)
rheomap_test(sim/neighbour_list_test rheomap_sim)
rheomap_test(sim/fill_test rheomap_sim)
rheomap_test(sim/cycle_statistics_test rheomap_sim)
rheomap_test(sim/run_control_test rheomap_sim)
rheomap_test(sim/recording_extension_test rheomap_sim)
rheomap_test(sim/warm_start_test rheomap_sim)
rheomap_test(sim/checkpoint_test rheomap_sim)
rheomap_test(sim/h5_reader_test rheomap_sim)
rheomap_test(sim/host_test rheomap_sim)

rheomap_test(render/render_test rheomap_render)
rheomap_renders(render_test)

rheomap_test(maps/analysis/cg_test rheomap_analysis)
rheomap_test(maps/analysis/analysis_test rheomap_analysis)
rheomap_test(maps/analysis/body_order_test rheomap_analysis)
rheomap_test(maps/analysis/accuracy_test rheomap_analysis rheomap_render)
rheomap_test(maps/analysis/host_response_test rheomap_analysis)
rheomap_renders(accuracy_test)

rheomap_test(maps/sweep/refined_plane_test rheomap_sweep)
rheomap_test(maps/sweep/sweep_test rheomap_sweep rheomap_render)
rheomap_renders(sweep_test)

rheomap_test(maps/figures/map_test rheomap_figures)
rheomap_renders(map_test)
rheomap_test(maps/figures/picture_text_test rheomap_figures)
rheomap_renders(picture_text_test)

rheomap_test(app/cli_test rheomap_sim rheomap_render nlohmann_json::nlohmann_json)
rheomap_renders(cli_test)
rheomap_test(app/report_test rheomap_render nlohmann_json::nlohmann_json)
rheomap_renders(report_test)

# The layer order and the records' ownership of their formats, on the sources themselves.
add_test(NAME Layers.IncludesFollowTheLayerOrder COMMAND bash ${PROJECT_SOURCE_DIR}/tests/layers.sh)

# The readers under fuzzing: their corpora replayed (tests/fuzz/CMakeLists.txt).
add_subdirectory(fuzz)
