# ppc_eval
