sk_module(conjunction DEPS sk_maneuver)
