# ppc_metrics: see the sources in this folder.
