# Line plots as PNG (docs/plots.md): series, reference lines, shaded regions, axes, legend, on the
# sweep maps' raster and PNG writer (dsl/sweep/image.h, png_writer.h).
add_library(ukemi_plot plot.cc run_plots.cc)
target_include_directories(ukemi_plot PUBLIC ${UKEMI_SOURCE_DIR})
target_link_libraries(ukemi_plot PUBLIC ukemi_dsl_sweep PRIVATE ukemi_warnings)
# run_plots.cc: the plots of `ukemi run --plots` and `ukemi compare --plots` (engine recordings).
target_link_libraries(ukemi_plot PUBLIC ukemi_engine)
