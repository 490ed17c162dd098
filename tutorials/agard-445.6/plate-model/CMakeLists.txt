# The AGARD 445.6 plate model of this tutorial (not of the generic structure library): the wing's
# planform, thickness and material sets as a ShellModel (AgardWingModel), the material update to
# Yates' frequencies (AgardMaterialFit), and make-agard-plate, which writes it as NASTRAN bulk
# data for structure-plate. The airfoil ordinates are the flow solver's (the same NACA 65A004 the
# flow mesh is cut from).
add_library(agard_plate_model STATIC AgardWingModel.cpp AgardMaterialFit.cpp)
target_include_directories(agard_plate_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(agard_plate_model PUBLIC structure_solver PRIVATE tether_warnings)
add_executable(make-agard-plate make_agard_plate.cpp)
target_link_libraries(make-agard-plate PRIVATE agard_plate_model tether_warnings)
target_compile_definitions(make-agard-plate PRIVATE TETHER_AIRFOIL_DIR="${PROJECT_SOURCE_DIR}/participants/flow/data/airfoils")
install(TARGETS make-agard-plate RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
