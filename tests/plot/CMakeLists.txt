cograsp_gtest(test_plot SOURCES test_plot.cc LIBS cograsp_plot PNG::PNG)
