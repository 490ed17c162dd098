# Python bindings (pybind11): the module `tether`, written to build/python so that
# PYTHONPATH=build/python python3 -c "import tether" works from the build tree.
# NO_EXTRAS: no LTO (a serial link step and a warning for nothing here) and no stripping.
pybind11_add_module(tether_python NO_EXTRAS src/tether_python.cpp)
set_target_properties(tether_python PROPERTIES OUTPUT_NAME tether
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_link_libraries(tether_python PRIVATE Tether::tether)
install(TARGETS tether_python LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages)


# preCICE's module name as an alias package (adapters/python/precice), for pyprecice scripts:
# copied to build/python/precice-compat and installed with the precice-compat component only,
# since it would shadow a real pyprecice.
configure_file(precice/__init__.py ${PROJECT_BINARY_DIR}/python/precice-compat/precice/__init__.py
               COPYONLY)
install(FILES precice/__init__.py DESTINATION ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages/precice
        COMPONENT precice-compat EXCLUDE_FROM_ALL)
install(TARGETS tether_python LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages
        COMPONENT precice-compat EXCLUDE_FROM_ALL)
