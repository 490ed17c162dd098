# The flutter tool's own checks (tools/flutter/test_*.py): each script imports the tether_flutter
# package from this folder and exits non-zero on a failed check.
set(TETHER_PYTHON /usr/bin/python3)
foreach(check IN ITEMS
    "damping_estimators\;test_damping.py\;60"  # estimators on signals of known damping
    "modal_damping\;test_modal.py\;60"         # every mode of modal coordinates, named by shape
    "search\;test_search.py\;600"              # the search on responses of known damping
    "theodorsen\;test_theodorsen.py\;60"       # linear incompressible flutter, the textbook case
    "possio\;test_possio.py\;120")             # compressible linear flutter (Possio's kernel)
  list(GET check 0 name)
  list(GET check 1 script)
  list(GET check 2 timeout)
  add_test(NAME tools.flutter_${name} COMMAND ${TETHER_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/${script})
  set_tests_properties(tools.flutter_${name} PROPERTIES TIMEOUT ${timeout} LABELS "unit")
endforeach()
