find_package(Catch2 2 REQUIRED)
include(Catch)

function(sp_add_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE CGAL::Surface_partitioning Catch2::Catch2)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  target_compile_definitions(${name} PRIVATE
    SP_SHARED_DATA_DIR="${CMAKE_SOURCE_DIR}/../shared/data"
    SP_EXAMPLE_DATA_DIR="${CMAKE_SOURCE_DIR}/examples/data")
  catch_discover_tests(${name} PROPERTIES SKIP_RETURN_CODE 77)
endfunction()

sp_add_test(test_parameters)
sp_add_test(test_g1_partition)
sp_add_test(test_g1_ground_truth)
sp_add_test(test_planar_regions)
sp_add_test(test_vertex_curvatures)
sp_add_test(test_curvature_histogram)
sp_add_test(test_g2_partition)
sp_add_test(test_surface_classification)
sp_add_test(test_mesh_io)
sp_add_test(test_fe_io)
sp_add_test(test_server_api)
target_link_libraries(test_server_api PRIVATE nlohmann_json::nlohmann_json)
sp_add_test(test_hybrid_ground_truth)

# The command-line tool and the examples, run as programs.
add_test(NAME tool_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_tool.sh $<TARGET_FILE:surface_partitioning>
         ${CMAKE_SOURCE_DIR}/examples/data)
foreach(ex g1_partition_example hybrid_partition_example interactive_refinement_example fe_boundary_example)
  add_test(NAME example_${ex} COMMAND ${ex} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endforeach()

# Bad input to every example and benchmark program (issue 33): a message and a non-zero exit, no abort;
# the bench's large-mesh path on a small .off and .off.gz.
if(TARGET bench_pipeline AND TARGET score_against_ground_truth)
  add_test(NAME programs_bad_input COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_programs_bad_input.sh
           ${CMAKE_BINARY_DIR}/bin ${CMAKE_SOURCE_DIR}/examples/data/plate_holes.off ${CMAKE_CURRENT_BINARY_DIR}/programs_bad_input)
  set_tests_properties(programs_bad_input PROPERTIES TIMEOUT 900)
endif()

# The scoring program, two runs at once (skipped, exit 77, without ../shared/data).
if(TARGET score_against_ground_truth)
  add_test(NAME score_tool_concurrent COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_score_tool.sh
           $<TARGET_FILE:score_against_ground_truth> ${CMAKE_SOURCE_DIR}/../shared/data ${CMAKE_CURRENT_BINARY_DIR}/score_tool)
  set_tests_properties(score_tool_concurrent PROPERTIES SKIP_RETURN_CODE 77)
endif()

# Our FE outputs read by Gmsh, VTK and CalculiX themselves (skipped loudly, exit 77, without them).
find_program(SP_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(SP_SYSTEM_PYTHON)
  add_test(NAME fe_clients COMMAND ${SP_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_fe_clients.py
           $<TARGET_FILE:surface_partitioning> ${CMAKE_SOURCE_DIR}/examples/data/plate_holes.brep
           ${CMAKE_CURRENT_BINARY_DIR}/fe_clients)
  set_tests_properties(fe_clients PROPERTIES SKIP_RETURN_CODE 77)
endif()

# The interactive tool in headless Chromium (skipped loudly, exit 77, without Chromium or playwright-core).
find_program(SP_NODE NAMES node nodejs)
if(SP_NODE)
  add_test(NAME browser_e2e COMMAND ${SP_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/test_browser.mjs $<TARGET_FILE:surface_partitioning>
           ${CMAKE_SOURCE_DIR}/examples/data/plate_holes.off ${CMAKE_CURRENT_BINARY_DIR}/browser)
  set_tests_properties(browser_e2e PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()

# The manual builds without a Doxygen warning (an undocumented public entity fails it).
if(DOXYGEN_FOUND)
  add_test(NAME manual_builds COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target doc)
endif()

# The installed package found by a separate project (find_package), on Surface_mesh and Polyhedron_3.
add_test(NAME install_find_package COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_install.sh ${CMAKE_BINARY_DIR}
         ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/install)
set_tests_properties(install_find_package PROPERTIES TIMEOUT 900)

# The Python module on numpy arrays, against the CLI (skipped, exit 77, without the module or numpy).
if(SP_SYSTEM_PYTHON AND SP_BUILD_PYTHON)
  add_test(NAME python_module COMMAND ${SP_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_python_module.py
           ${CMAKE_BINARY_DIR}/python $<TARGET_FILE:surface_partitioning> ${CMAKE_SOURCE_DIR}/examples/data
           ${CMAKE_CURRENT_BINARY_DIR}/python_module)
  set_tests_properties(python_module PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
endif()
if(SP_SYSTEM_PYTHON AND TARGET surface_partitioning_python)
  add_test(NAME example_python COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${CMAKE_BINARY_DIR}/python
           ${SP_SYSTEM_PYTHON} ${CMAKE_SOURCE_DIR}/examples/python/partition_mesh.py
           ${CMAKE_SOURCE_DIR}/examples/data/plate_holes.off ${CMAKE_CURRENT_BINARY_DIR}/plate_holes_patches.vtu)
  set_tests_properties(example_python PROPERTIES PASS_REGULAR_EXPRESSION "16 patches")
  add_test(NAME example_python_meshio COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${CMAKE_BINARY_DIR}/python
           ${SP_SYSTEM_PYTHON} ${CMAKE_SOURCE_DIR}/examples/python/partition_with_meshio.py ""
           ${CMAKE_CURRENT_BINARY_DIR}/plate_patches_meshio.xdmf)
  set_tests_properties(example_python_meshio PROPERTIES SKIP_RETURN_CODE 77 PASS_REGULAR_EXPRESSION "16 patches")
endif()
