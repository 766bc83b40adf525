sk_module(sim DEPS sk_geo sk_collocation sk_leo sk_conjunction sk_cam PRIVATE_DEPS fmt::fmt)
