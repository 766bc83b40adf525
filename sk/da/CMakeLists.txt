sk_module(da DEPS sk_core)
