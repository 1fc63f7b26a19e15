# ppc_render: see the sources in this folder.
