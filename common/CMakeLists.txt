# common: errors with their exit codes, atomic files, logging, the thread limit of the parallel stages (oneTBB),
# and the TOML profiles of config/.
spiraldnc_library(common "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(common PUBLIC spdlog::spdlog fmt::fmt TBB::tbb PRIVATE tomlplusplus::tomlplusplus)
target_compile_definitions(common PUBLIC SPIRALDNC_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config"
                           SPIRALDNC_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
                           SPIRALDNC_VERSION="${PROJECT_VERSION}")
