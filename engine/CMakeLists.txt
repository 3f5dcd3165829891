# engine_gcode: the tool path model (engine/toolpath) and the G-code module (lexer, parser, modal state,
# writer, scan) that reads and writes it. dnc and simulator link this alone.
file(GLOB_RECURSE gcode_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/gcode/*.cpp"
     "${CMAKE_CURRENT_SOURCE_DIR}/toolpath/*.cpp")
spiraldnc_static_library(engine_gcode ${gcode_sources})
target_include_directories(engine_gcode PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(engine_gcode PUBLIC common PRIVATE nlohmann_json::nlohmann_json)
spiraldnc_target(engine_gcode)

# engine: mesh -> offset -> subdivide -> plan -> post, and the Z-map verification.
file(GLOB_RECURSE engine_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
list(FILTER engine_sources EXCLUDE REGEX "/engine/(gcode|toolpath)/")
spiraldnc_static_library(engine ${engine_sources})
target_include_directories(engine PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(engine PUBLIC engine_gcode common OpenMeshCore Eigen3::Eigen Threads::Threads
                      PRIVATE PNG::PNG nlohmann_json::nlohmann_json)
target_compile_definitions(engine PUBLIC _USE_MATH_DEFINES)
spiraldnc_target(engine)
