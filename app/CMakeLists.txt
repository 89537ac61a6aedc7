# The one program: main.cpp and a thin file per command.
# The version (the commit built from) is written at every build: pictures and pages carry it.
set(version_cpp ${CMAKE_CURRENT_BINARY_DIR}/version.cpp)
add_custom_target(rheomap_version BYPRODUCTS ${version_cpp}
                  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${version_cpp}
                          -DPROJECT_VERSION=${PROJECT_VERSION} -P ${CMAKE_CURRENT_SOURCE_DIR}/version.cmake)
add_executable(rheomap main.cpp run_command.cpp analyze_command.cpp render_command.cpp sweep_command.cpp accuracy_command.cpp frf_command.cpp
               point_process.cpp progress.cpp replicas.cpp report_command.cpp output_folder.cpp ${version_cpp})
add_dependencies(rheomap rheomap_version)
target_link_libraries(rheomap PRIVATE rheomap_figures rheomap_report CLI11::CLI11)
rheomap_renders(rheomap)
# The executable sits at the top of the build folder: build/rheomap.
set_target_properties(rheomap PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
