# ppc_train
