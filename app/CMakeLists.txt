# The one program: main.cpp and a thin file per command.
add_executable(rheomap main.cpp run_command.cpp analyze_command.cpp render_command.cpp sweep_command.cpp accuracy_command.cpp
               point_process.cpp progress.cpp replicas.cpp)
target_link_libraries(rheomap PRIVATE rheomap_figures CLI11::CLI11)
rheomap_renders(rheomap)
# The executable sits at the top of the build folder: build/rheomap.
set_target_properties(rheomap PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
