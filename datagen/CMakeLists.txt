# ppc_datagen
