sk_module(optim DEPS sk_core PkgConfig::CLP)
