# ppc_refine: see the sources in this folder.
