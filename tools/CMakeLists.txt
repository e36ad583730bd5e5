# The command-line tool; `serve` (the interactive page) needs cpp-httplib and nlohmann-json.
sp_add_program(surface_partitioning surface_partitioning.cpp)
target_link_libraries(surface_partitioning PRIVATE PkgConfig::HTTPLIB nlohmann_json::nlohmann_json)
target_compile_definitions(surface_partitioning PRIVATE SP_WEB_DIR="${CMAKE_CURRENT_SOURCE_DIR}/web")
