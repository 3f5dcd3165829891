# dnc: drip-feed over a serial line, journal, resume. Uses engine's G-code module, nothing else of engine.
spiraldnc_library(dnc "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(dnc PUBLIC engine_gcode common Boost::system Threads::Threads PkgConfig::LIBSERIAL
                      PRIVATE OpenSSL::Crypto ZLIB::ZLIB nlohmann_json::nlohmann_json)
