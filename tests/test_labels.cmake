# ctest labels (CMakeLists.txt reads this after the tests doctest discovered): `unit` for the doctest
# unit tests, `scenario` for those that run the real binary, and `slow` for the scenario tests that
# take several seconds each on a two-core machine (runs killed and resumed, sweeps, thread
# comparisons of whole drives), so `ctest -LE slow` is a quick pass while editing.
foreach(test IN LISTS crushbox_tests_TESTS)
  set_tests_properties("${test}" PROPERTIES LABELS unit)
endforeach()
foreach(test IN LISTS crushbox_scenario_tests_TESTS)
  if(test MATCHES "^(resume|sweep|study|stops|from state|run: same scenario|soft: one thread)")
    set_tests_properties("${test}" PROPERTIES LABELS "scenario;slow")
  else()
    set_tests_properties("${test}" PROPERTIES LABELS scenario)
  endif()
endforeach()
