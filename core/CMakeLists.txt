# libppc_core: the layers, acyclic:
#   util <- geometry <- io <- {plot, render, model, metrics} <- {refine, synth} <- training
# (synth: the synthetic observations of ppc_datagen and ppc_train; training: the critic's training
# data and loop). The executables' libraries (datagen/, train/, eval/) sit side by side on top.
add_subdirectory(util)
add_subdirectory(geometry)
add_subdirectory(io)
add_subdirectory(plot)
add_subdirectory(render)
add_subdirectory(model)
add_subdirectory(metrics)
add_subdirectory(refine)
add_subdirectory(objects)
add_subdirectory(synth)
add_subdirectory(training)
add_subdirectory(cli)

add_library(ppc_core INTERFACE)
target_link_libraries(ppc_core INTERFACE ppc_util ppc_geometry ppc_io)
foreach(lib ppc_render ppc_model ppc_metrics ppc_refine ppc_refine_critic ppc_synth ppc_training)
  if(TARGET ${lib})
    target_link_libraries(ppc_core INTERFACE ${lib})
  endif()
endforeach()
