# The flutter tool's own checks (tools/flutter/test_*.py): each script imports the tether_flutter
# package from this folder and exits non-zero on a failed check.
function(tether_flutter_check name script timeout)
  add_test(NAME tools.flutter_${name} COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/${script})
  set_tests_properties(tools.flutter_${name} PROPERTIES TIMEOUT ${timeout} LABELS "unit")
endfunction()

tether_flutter_check(damping_estimators test_damping.py 60) # estimators on signals of known damping
tether_flutter_check(modal_damping test_modal.py 60)        # every mode of modal coordinates, by shape
tether_flutter_check(search test_search.py 600)             # the search on responses of known damping
tether_flutter_check(theodorsen test_theodorsen.py 60)      # linear incompressible flutter, textbook case
tether_flutter_check(possio test_possio.py 120)             # compressible linear flutter (Possio's kernel)
tether_flutter_check(doublet_lattice test_doublet_lattice.py 120) # unsteady lattice vs 2D theory
tether_flutter_check(runs test_runs.py 60)                  # kept runs: cache by command, run summary
tether_flutter_check(rom test_rom.py 120)                   # ROM: identification, coupled roots, Theodorsen section
