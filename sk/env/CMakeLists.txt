sk_module(env DEPS sk_orbit ZLIB::ZLIB)
