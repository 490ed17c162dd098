# calculix-modes, a mode-table pre-processor (not a coupling adapter: it never calls the coupling
# API): it turns the native plate model into a CalculiX deck, runs ccx (Debian calculix-ccx) and
# writes the mode table structure-modal couples with.
add_library(calculix_modes STATIC src/CalculixDeck.cpp src/CalculixResults.cpp src/ModeSlopes.cpp)
target_include_directories(calculix_modes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(calculix_modes PUBLIC structure_solver PRIVATE tether_warnings)
add_executable(calculix-modes src/calculix_modes.cpp)
target_link_libraries(calculix-modes PRIVATE calculix_modes tether_warnings)
install(TARGETS calculix-modes RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

