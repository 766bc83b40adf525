sk_module(io DEPS sk_sim tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json ZLIB::ZLIB)
