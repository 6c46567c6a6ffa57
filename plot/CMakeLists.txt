# Line plots as PNG (docs/plots.md): series, reference lines, shaded regions, axes, legend, drawn
# by cairo in DejaVu Sans (canvas.cc, the only file that sees cairo) and encoded by the image
# library's PNG writer (image/). run_plots.cc: the plots of `ukemi run --plots` and
# `ukemi compare --plots` (engine recordings). ukemi_canvas alone is what the sweep maps use.
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET GLOBAL cairo)
pkg_check_modules(FREETYPE REQUIRED IMPORTED_TARGET GLOBAL freetype2)
add_library(ukemi_canvas canvas.cc)
target_include_directories(ukemi_canvas PUBLIC ${UKEMI_SOURCE_DIR})
target_link_libraries(ukemi_canvas PUBLIC ukemi_image PRIVATE ukemi_warnings PkgConfig::CAIRO
                      PkgConfig::FREETYPE)
add_library(ukemi_plot plot.cc run_plots.cc)
target_include_directories(ukemi_plot PUBLIC ${UKEMI_SOURCE_DIR})
target_link_libraries(ukemi_plot PUBLIC ukemi_canvas ukemi_image ukemi_report ukemi_engine
                      PRIVATE ukemi_warnings)
