# Bindings of tether::Participant for other languages (issue #10).
add_subdirectory(c)
