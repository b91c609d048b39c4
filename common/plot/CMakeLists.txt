# cograsp_plot: figures (heatmaps, bar charts, line plots) drawn with Cairo and
# written as PNG, SVG or PDF. Depends on Cairo only. See README.md.
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET GLOBAL cairo)
add_library(cograsp_plot
  src/canvas.cc
  src/text.cc
  src/colormap.cc
  src/chart_common.cc
  src/heatmap.cc
  src/bar_chart.cc
  src/line_plot.cc
)
target_include_directories(cograsp_plot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cograsp_plot PRIVATE PkgConfig::CAIRO)
cograsp_warnings(cograsp_plot)
