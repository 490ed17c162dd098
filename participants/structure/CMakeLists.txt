# The structural participants (typical section, FE plate, modal model): one library with the
# models, integrators and the NASTRAN bulk-data reader (no coupling API in it), plus one program
# per participant whose adapter.cpp is the only file that calls tether::Participant.
find_package(Spectra REQUIRED)

file(GLOB_RECURSE STRUCTURE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(NOT STRUCTURE_SOURCES)
  return()  # nothing to build yet (the library is filled in piece by piece)
endif()
add_library(structure_solver STATIC ${STRUCTURE_SOURCES})
target_include_directories(structure_solver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(structure_solver PUBLIC participant_common Eigen3::Eigen Spectra::Spectra PRIVATE tether_warnings)

# The coupling adapter shared by the linear participants (plate, modal): the one piece that
# links the coupling library.
add_library(structure_adapter STATIC adapter/LinearStructureAdapter.cpp)
target_include_directories(structure_adapter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/adapter)
target_link_libraries(structure_adapter PUBLIC structure_solver Tether::tether PRIVATE tether_warnings)

# One program per participant folder: every .cpp in it (main.cpp, adapter.cpp, ...).
foreach(program typical-section plate modal)
  file(GLOB program_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${program}/*.cpp)
  if(program_sources)
    add_executable(${program} ${program_sources})
    set_target_properties(${program} PROPERTIES OUTPUT_NAME structure-${program})
    target_link_libraries(${program} PRIVATE structure_adapter tether_warnings)
    install(TARGETS ${program} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  endif()
endforeach()

# The CalculiX mode-table pre-processor (tools/calculix: calculix-modes).
add_subdirectory(tools/calculix)
