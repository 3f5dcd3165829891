# simulator: an 802D-class control on a pseudo-tty. Uses engine's G-code module, nothing else of engine.
spiraldnc_library(simulator "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(simulator PUBLIC engine_gcode common Boost::system Threads::Threads
                      PRIVATE nlohmann_json::nlohmann_json)
