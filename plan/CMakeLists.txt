# cograsp-plan: a whole trial in one process, with its exports. See README.md.
add_executable(cograsp-plan cograsp_plan.cc plan_exports.cc)
target_link_libraries(cograsp-plan PRIVATE cograsp_planning cograsp_figures cograsp_plot cograsp_replay
                      cograsp_logging)
cograsp_warnings(cograsp-plan)
