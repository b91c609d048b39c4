# cograsp_plot: PNG figures with FreeType text (heatmaps, bar charts, line
# plots). Depends on libpng and FreeType only. See README.md.
find_package(Freetype REQUIRED)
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
target_link_libraries(cograsp_plot PRIVATE PNG::PNG Freetype::Freetype)
cograsp_warnings(cograsp_plot)
