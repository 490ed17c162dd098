add_library(solverdummy_lib STATIC SolverDummy.cpp)
target_include_directories(solverdummy_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(solverdummy_lib PUBLIC Tether::tether MPI::MPI_CXX PRIVATE tether_warnings)

add_executable(solverdummy solverdummy.cpp)
target_link_libraries(solverdummy PRIVATE solverdummy_lib tether_warnings)
add_executable(solverdummies-coupled solverdummies_coupled.cpp)
target_link_libraries(solverdummies-coupled PRIVATE solverdummy_lib tether_warnings Threads::Threads)
install(TARGETS solverdummy solverdummies-coupled RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The same protocol in C through Tether's C API (adapters/c).
add_executable(solverdummy-c c/solverdummy.c)
set_target_properties(solverdummy-c PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
target_link_libraries(solverdummy-c PRIVATE Tether::tetherc tether_warnings)
install(TARGETS solverdummy-c RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# ... and in Fortran through the Fortran module (adapters/fortran), when there is a compiler.
if(TETHER_HAVE_FORTRAN)
  add_executable(solverdummy-fortran fortran/solverdummy.f90)
  target_link_libraries(solverdummy-fortran PRIVATE Tether::tetherf)
  install(TARGETS solverdummy-fortran RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
