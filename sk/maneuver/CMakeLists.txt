sk_module(maneuver DEPS sk_propagate)
