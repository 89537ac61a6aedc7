add_library(rheomap_render STATIC colour_map.cpp headless_context.cpp image.cpp movie.cpp plane_view.cpp snapshot.cpp field_picture.cpp chart.cpp)
target_include_directories(rheomap_render PUBLIC ${PROJECT_SOURCE_DIR})
# libOSMesa first: VTK calls GL 1.1 functions directly, and OSMesa's exports reach the shared Mesa
# dispatch (libglapi) that the EGL driver sets too, so both backends work in one process.
target_link_libraries(rheomap_render PUBLIC PkgConfig::OSMESA OpenGL::EGL ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS rheomap_render MODULES ${VTK_LIBRARIES})
# Executables that render must export glXGetProcAddressARB / glxewInit (headless_context.cpp).
function(rheomap_renders target)
  set_target_properties(${target} PROPERTIES ENABLE_EXPORTS ON)
  target_link_options(${target} PRIVATE -Wl,--undefined=glxewInit -Wl,--undefined=glXGetProcAddressARB)
endfunction()
