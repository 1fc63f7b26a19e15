ppc_add_test(NAME plot/plot_test SRCS plot_test.cc LINK_LIBS ppc_plot ppc_io)
