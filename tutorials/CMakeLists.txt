add_subdirectory(solverdummies)

add_subdirectory(agard-445.6/plate-model)
