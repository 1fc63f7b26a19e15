# ppc_metrics: pose errors, recall aggregation and table writers (paper section 4.2).
ppc_add_library(ppc_metrics
  SRCS bop_errors.cc bop_recall.cc kd_tree.cc pose_error.cc recall.cc instances_csv.cc score_estimates.cc tables.cc
  PUBLIC_LINK_LIBS ppc_io ppc_geometry nlohmann_json::nlohmann_json)
