sk_module(propagate DEPS sk_dynamics)
