# The command-line tool; `serve` (the interactive page) needs cpp-httplib and nlohmann-json.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
find_package(nlohmann_json 3 REQUIRED)
sp_add_program(surface_partitioning surface_partitioning.cpp)
target_link_libraries(surface_partitioning PRIVATE PkgConfig::HTTPLIB nlohmann_json::nlohmann_json)
target_compile_definitions(surface_partitioning PRIVATE SP_WEB_DIR="${CMAKE_CURRENT_SOURCE_DIR}/web")
