sk_module(leo DEPS sk_maneuver)
