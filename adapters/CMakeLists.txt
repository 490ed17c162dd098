# Bindings of tether::Participant for other languages (issue #10). Fortran is enabled in the
# top-level CMakeLists.txt when a compiler is found (TETHER_HAVE_FORTRAN); Python when pybind11
# and the Python headers are there (TETHER_HAVE_PYTHON).
add_subdirectory(c)
add_subdirectory(precice-compat)
if(TETHER_HAVE_FORTRAN)
  add_subdirectory(fortran)
endif()
if(TETHER_HAVE_PYTHON)
  add_subdirectory(python)
endif()
