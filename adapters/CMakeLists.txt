# Bindings of tether::Participant for other languages (issue #10). Fortran is enabled in the
# top-level CMakeLists.txt when a compiler is found (TETHER_HAVE_FORTRAN).
add_subdirectory(c)
if(TETHER_HAVE_FORTRAN)
  add_subdirectory(fortran)
endif()
