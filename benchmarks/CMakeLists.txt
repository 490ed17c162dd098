# Benchmarks are programs that print numbers; they are never run as tests.
add_executable(implicit-window-cost implicit_window_cost.cpp)
target_link_libraries(implicit-window-cost PRIVATE Tether::tether tether_warnings Threads::Threads)

add_executable(flow-performance flow_performance.cpp)
target_link_libraries(flow-performance PRIVATE flow_solver tether_warnings)
target_compile_definitions(flow-performance PRIVATE TETHER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(sockets-exchange-cost sockets_exchange_cost.cpp)
target_link_libraries(sockets-exchange-cost PRIVATE Tether::tether tether_warnings)

# Run through mpi-exchange-cost.sh (both sides, both MPI launch modes).
add_executable(mpi-exchange-cost mpi_exchange_cost.cpp)
target_link_libraries(mpi-exchange-cost PRIVATE Tether::tether MPI::MPI_CXX tether_warnings)
# Run through implicit-window-mpi.sh (explicit and implicit windows against raw MPI, issue 25).
add_executable(implicit-mpi-window-cost implicit_mpi_window_cost.cpp)
target_link_libraries(implicit-mpi-window-cost PRIVATE Tether::tether MPI::MPI_CXX tether_warnings)
# The same case through preCICE's API on Tether (adapters/precice-compat); precice-side-by-side.sh
# builds this source against preCICE itself too.
add_executable(precice-window-cost precice_window_cost.cpp)
target_link_libraries(precice-window-cost PRIVATE precice::precice MPI::MPI_CXX tether_warnings)
# Run through distributed-exchange-cost.sh (R + R ranks, point-to-point vs gather-scatter).
add_executable(distributed-exchange-cost distributed_exchange_cost.cpp)
target_link_libraries(distributed-exchange-cost PRIVATE Tether::tether MPI::MPI_CXX tether_warnings)

# Mapping set-up and per-map times on the thin wing (issue 4).
add_executable(mapping-cost mapping_cost.cpp)
target_link_libraries(mapping-cost PRIVATE tether_internal tether_warnings)

# FE plate speed targets: modal analysis of 10,000 nodes, one transient step of the AGARD wing (issue 5).
add_executable(structure-performance structure_performance.cpp)
target_link_libraries(structure-performance PRIVATE agard_plate_model tether_warnings)
target_compile_definitions(structure-performance PRIVATE TETHER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Flow mesh deformation (src/deform): cost per deform() call of each method on the thesis
# C-mesh and a 3D slab, against one unsteady flow step.
add_executable(mesh-deformation-cost mesh_deformation_cost.cpp)
target_link_libraries(mesh-deformation-cost PRIVATE flow_solver tether_warnings)
target_compile_definitions(mesh-deformation-cost PRIVATE TETHER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
