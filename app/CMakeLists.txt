add_library(rheomap_app STATIC progress.cpp summary_json.cpp render_command.cpp analyze_command.cpp fields_pictures.cpp energy_pictures.cpp
            sweep_table.cpp sweep_maps.cpp phase_map_picture.cpp damping_contour_picture.cpp montage_picture.cpp study_picture.cpp)
target_include_directories(rheomap_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rheomap_app PUBLIC rheomap_sim rheomap_maps rheomap_render nlohmann_json::nlohmann_json CLI11::CLI11)

add_executable(rheomap main.cpp run_command.cpp sweep_command.cpp accuracy_command.cpp)
target_link_libraries(rheomap PRIVATE rheomap_app)
rheomap_renders(rheomap)
# The executable sits at the top of the build folder: build/rheomap.
set_target_properties(rheomap PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
