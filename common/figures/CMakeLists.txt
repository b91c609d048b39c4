# cograsp_figures: the pictures of one in-process trial (the Fig. 5 heatmap spec of
# its QT matrix, its .glb scene), shared by cograsp-plan and the experiment report.
# Depends on planning and plot, which must not depend on each other. See README.md.
add_library(cograsp_figures src/trial_figures.cc)
target_include_directories(cograsp_figures PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cograsp_figures PUBLIC cograsp_planning cograsp_plot)
cograsp_warnings(cograsp_figures)
