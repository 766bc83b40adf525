sk_module(core DEPS Eigen3::Eigen PkgConfig::ERFA fmt::fmt)
