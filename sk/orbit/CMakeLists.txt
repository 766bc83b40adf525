sk_module(orbit DEPS sk_core)
