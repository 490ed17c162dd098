# Integration tests: whole coupled runs through the public API (two participants in two threads)
# and the command-line tools.
file(GLOB TETHER_INTEGRATION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*Test.cpp)

# A participant that crashes on purpose, for the tests of a dying partner.
add_executable(crashing-participant crashing_participant.cpp)
target_link_libraries(crashing-participant PRIVATE Tether::tether tether_warnings)
# The C API called in a wrong order, for the messages of LanguageBindingsTest.
add_executable(c-api-misuse c_api_misuse.c)
target_link_libraries(c-api-misuse PRIVATE Tether::tetherc)
# Both sides of a small nonlinear coupled problem, run on 1 + 1 and N + M ranks by MpiTest.
add_executable(distributed-participant distributed_participant.cpp)
target_link_libraries(distributed-participant PRIVATE Tether::tether MPI::MPI_CXX tether_warnings)
# One participant of the linear network problem (a chain or a star of coupling schemes), run as
# three processes by MultiSchemeTest.
add_executable(linear-network-participant linear_network.cpp)
target_link_libraries(linear-network-participant PRIVATE Tether::tether tether_warnings)
# The flow-coupling tests' dummy structure as a separate process (m2n:mpi via tether run).
add_executable(pitching-structure pitching_structure.cpp)
target_link_libraries(pitching-structure PRIVATE Tether::tether tether_warnings)
tether_add_test_executable(test-integration integration ${TETHER_INTEGRATION_SOURCES})
target_link_libraries(test-integration PRIVATE solverdummy_lib structure_adapter)
target_compile_definitions(test-integration PRIVATE
  TETHER_CLI="$<TARGET_FILE:tether-cli>"
  SOLVERDUMMIES_COUPLED="$<TARGET_FILE:solverdummies-coupled>"
  SOLVERDUMMY="$<TARGET_FILE:solverdummy>"
  SOLVERDUMMY_C="$<TARGET_FILE:solverdummy-c>"
  C_API_MISUSE="$<TARGET_FILE:c-api-misuse>"
  CRASHING_PARTICIPANT="$<TARGET_FILE:crashing-participant>"
  DISTRIBUTED_PARTICIPANT="$<TARGET_FILE:distributed-participant>"
  LINEAR_NETWORK_PARTICIPANT="$<TARGET_FILE:linear-network-participant>"
  FLOW_SOLVER="$<TARGET_FILE:flow-solver>"
  PITCHING_STRUCTURE="$<TARGET_FILE:pitching-structure>"
  MPIRUN="${MPIEXEC_EXECUTABLE}")
if(TETHER_HAVE_PYTHON)
  target_compile_definitions(test-integration PRIVATE TETHER_PYTHON_DIR="${PROJECT_BINARY_DIR}/python")
  add_dependencies(test-integration tether_python)
endif()
if(TETHER_HAVE_FORTRAN)
  target_compile_definitions(test-integration PRIVATE
    SOLVERDUMMY_FORTRAN="$<TARGET_FILE:solverdummy-fortran>")
  add_dependencies(test-integration solverdummy-fortran)
endif()
add_dependencies(test-integration tether-cli solverdummies-coupled solverdummy solverdummy-c c-api-misuse crashing-participant
                 distributed-participant linear-network-participant flow-solver pitching-structure)

# The Isogai tutorial's quick variant (coarse mesh, M 0.825): damped 20 % below the coarse mesh's
# flutter point, divergent 20 % above (tutorials/isogai-typical-section/quick_check.py).
add_test(NAME tutorial.isogai_quick_check
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tutorials/isogai-typical-section/quick_check.py
                 --build ${PROJECT_BINARY_DIR} --workdir ${CMAKE_CURRENT_BINARY_DIR}/isogai-quick-check)
set_tests_properties(tutorial.isogai_quick_check PROPERTIES TIMEOUT 300 LABELS "integration")

# The Isogai reduced-order model on the coarse mesh at M 0.3: one forced-noise run (and its half-
# amplitude twin) and two coupled responses at the ROM's flutter V* -1 % / +1 %: damped / divergent
# (tutorials/isogai-typical-section/rom_check.py).
add_test(NAME tutorial.isogai_rom_check
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tutorials/isogai-typical-section/rom_check.py
                 --build ${PROJECT_BINARY_DIR} --workdir ${CMAKE_CURRENT_BINARY_DIR}/isogai-rom-check)
set_tests_properties(tutorial.isogai_rom_check PROPERTIES TIMEOUT 300 LABELS "integration")

# The Isogai chain against linear theory: at M 0.3 on the thesis mesh, damped at 0.85 and
# divergent at 0.98 times Theodorsen's flutter V* (two responses of ~4.5 min each, one at a time).
add_test(NAME tutorial.isogai_low_mach_theodorsen
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tutorials/isogai-typical-section/low_mach_check.py
                 --build ${PROJECT_BINARY_DIR} --workdir ${CMAKE_CURRENT_BINARY_DIR}/isogai-low-mach)
set_tests_properties(tutorial.isogai_low_mach_theodorsen PROPERTIES TIMEOUT 2400 LABELS "integration"
                     COST 1000) # start it first: the longest test by far (clean builds have no timing history)

# The AGARD 445.6 tutorial's pipeline, small: Gmsh mesh, steady flow, three coupled windows with
# the plate and with Yates' modes (tutorials/agard-445.6/smoke_check.py).
add_test(NAME tutorial.agard_smoke
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tutorials/agard-445.6/smoke_check.py
                 --build ${PROJECT_BINARY_DIR} --workdir ${CMAKE_CURRENT_BINARY_DIR}/agard-smoke)
set_tests_properties(tutorial.agard_smoke PROPERTIES TIMEOUT 300 LABELS "integration")

# The vortex lattice that checks the AGARD flow meshes' steady lift, against the DATCOM formula.
add_test(NAME tutorial.agard_vortex_lattice
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tutorials/agard-445.6/test_vortex_lattice.py)
set_tests_properties(tutorial.agard_vortex_lattice PROPERTIES TIMEOUT 60 LABELS "unit")

# The AGARD chain's flutter point on the coarse mesh against its regression reference (two
# coupled responses at the reference -5 % / +5 %: damped / divergent, the zero within 2 %).
add_test(NAME tutorial.agard_flutter_regression
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tutorials/agard-445.6/regression_check.py
                 --build ${PROJECT_BINARY_DIR} --workdir ${CMAKE_CURRENT_BINARY_DIR}/agard-regression)
set_tests_properties(tutorial.agard_flutter_regression PROPERTIES TIMEOUT 300 LABELS "integration")

# The reduced-order model on the same coarse mesh: one forced-motion run of the plate's four
# modes, its flutter V* (Newmark-stepped structure) within 2 % of the coarse-mesh search's.
add_test(NAME tutorial.agard_rom_check
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tutorials/agard-445.6/rom_check.py
                 --build ${PROJECT_BINARY_DIR} --workdir ${CMAKE_CURRENT_BINARY_DIR}/agard-rom)
set_tests_properties(tutorial.agard_rom_check PROPERTIES TIMEOUT 400 LABELS "integration")
