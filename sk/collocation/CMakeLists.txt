sk_module(collocation DEPS sk_geo)
