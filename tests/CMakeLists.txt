# One GoogleTest executable per module folder under tests/unit (mirrors coupling-lib/src), plus
# integration tests. Every test runs with a timeout so a hung coupling can never stall CI.
include(GoogleTest)
set(TETHER_TEST_TIMEOUT 120)

# tether_add_test_executable(NAME LABEL sources...)
function(tether_add_test_executable name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE tether_internal tether_warnings GTest::gtest_main GTest::gmock)
  target_compile_definitions(${name} PRIVATE
    TETHER_SOURCE_DIR="${PROJECT_SOURCE_DIR}" TETHER_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT ${TETHER_TEST_TIMEOUT} LABELS "${label}")
endfunction()

file(GLOB TETHER_UNIT_DIRS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/unit/*)
foreach(dir ${TETHER_UNIT_DIRS})
  if(IS_DIRECTORY ${dir})
    file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${dir}/*.cpp)
    if(sources)
      get_filename_component(module ${dir} NAME)
      tether_add_test_executable(test-${module} unit ${sources})
      if(module STREQUAL "flow")
        target_link_libraries(test-${module} PRIVATE flow_solver)
      endif()
      if(module STREQUAL "structure" AND TARGET structure_solver)
        target_link_libraries(test-${module} PRIVATE structure_solver)
      endif()
    endif()
  endif()
endforeach()

add_subdirectory(integration)
add_subdirectory(precice-compat)

# The flow solver distributed over two MPI ranks against one rank (tests/parallel).
add_executable(test-flow-parallel parallel/FlowParallelTest.cpp)
target_link_libraries(test-flow-parallel PRIVATE flow_solver tether_warnings GTest::gtest)
target_compile_definitions(test-flow-parallel PRIVATE TETHER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME flow.parallel_two_ranks
         COMMAND ${MPIEXEC_EXECUTABLE} -np 2 --bind-to none --oversubscribe
                 $<TARGET_FILE:test-flow-parallel>)
set_tests_properties(flow.parallel_two_ranks PROPERTIES TIMEOUT 300 LABELS "integration"
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_oob_tcp_if_include=lo;OMPI_MCA_btl_tcp_if_include=lo")

# Install rules, the CMake package and the pkg-config file, exercised by an external consumer.
add_test(NAME install.find_package_and_pkg_config
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/check-install.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(install.find_package_and_pkg_config PROPERTIES TIMEOUT 300 LABELS "integration")

# The Python module's own checks (adapters/python/tests): shapes, exceptions, version.
if(TETHER_HAVE_PYTHON)
  add_test(NAME adapters.python_module
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/adapters/python/tests/test_tether_module.py)
  set_tests_properties(adapters.python_module PROPERTIES TIMEOUT 60 LABELS "unit"
                       ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python")
endif()

# CalculiX (S8R) against the native plate solver on the same 24 x 40 quadrilateral AGARD plate:
# modes 1-4 within 2 % in frequency, MAC of shapes and rotations, mass normalization.
add_test(NAME structure.calculix_modes_match_native_plate
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/participants/structure/tools/calculix/tests/check_modes.py
                 --build ${PROJECT_BINARY_DIR} --workdir ${CMAKE_CURRENT_BINARY_DIR}/calculix-check-modes)
set_tests_properties(structure.calculix_modes_match_native_plate PROPERTIES TIMEOUT 300 LABELS "integration")
tether_add_test_executable(test-calculix unit
                           ${PROJECT_SOURCE_DIR}/participants/structure/tools/calculix/tests/CalculixModesTest.cpp)
target_link_libraries(test-calculix PRIVATE calculix_modes)
# The AGARD tutorial's plate model (tutorials/agard-445.6/plate-model) against Yates' frequencies.
tether_add_test_executable(test-agard-plate unit
                           ${PROJECT_SOURCE_DIR}/tutorials/agard-445.6/plate-model/tests/AgardWingModelTest.cpp)
target_link_libraries(test-agard-plate PRIVATE agard_plate_model)
