include(GoogleTest)

function(rheomap_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE rheomap_app GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE RHEOMAP_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                             RHEOMAP_BINARY="$<TARGET_FILE:rheomap>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 1200)
endfunction()

rheomap_test(collision_test)
rheomap_test(energy_test)
rheomap_test(friction_test)
rheomap_test(cli_test)
rheomap_test(paper_scene_test)
rheomap_test(fill_test)
rheomap_test(render_test)
rheomap_renders(render_test)
rheomap_renders(cli_test)
