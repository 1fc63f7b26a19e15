# ppc_model: see the sources in this folder.
