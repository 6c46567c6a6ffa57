# Line plots as PNG (docs/plots.md): series, reference lines, shaded regions, axes, legend, on the
# image library's raster and PNG encoder (image/). run_plots.cc: the plots of `ukemi run --plots`
# and `ukemi compare --plots` (engine recordings).
add_library(ukemi_plot plot.cc run_plots.cc)
target_include_directories(ukemi_plot PUBLIC ${UKEMI_SOURCE_DIR})
target_link_libraries(ukemi_plot PUBLIC ukemi_image ukemi_report ukemi_engine PRIVATE ukemi_warnings)
