# ctest labels (CMakeLists.txt reads this after the tests doctest discovered): `unit` for the doctest
# unit tests, `scenario` for those that run the real binary, and `slow` for the scenario tests that
# take several seconds each on a two-core machine (runs killed and resumed, sweeps, thread
# comparisons of whole drives), so `ctest -LE slow` is a quick pass while editing.
#
# `make test-sanitize` runs every test not slow and, of the slow ones, those named below: one of
# each family, each reaching code the quick tests do not (a box2d and a soft checkpoint written
# and read, a sweep resuming a killed run, a study gathered, a drive from a final.bed, a disk that
# fills, two runs compared file for file). The other slow tests repeat those code paths at other
# moments of a run (under the sanitizers they would take three quarters of that pass), and are
# labelled `sanitizer_skip` too: that pass is `ctest -LE sanitizer_skip`.
set(crushbox_sanitized_slow_tests
    "resume: killed just after a crush"
    "resume: the soft method, killed while settling and just after a crush, resumes exactly (springs kept)"
    "sweep: a run killed mid-drive is resumed from its checkpoint"
    "study: runs accumulate in the study across sweep folders, a held run is not run again, gather rebuilds the tables"
    "from state: the second pile driven from the first pile's final.bed is the two-pile run's second pile, bit for bit"
    "stops: a disk that fills during the run: exit 2, the checkpoint readable, resumed elsewhere it is the same run"
    "run: same scenario, seed and binary give the same files")
foreach(test IN LISTS crushbox_tests_TESTS)
  set_tests_properties("${test}" PROPERTIES LABELS unit)
endforeach()
set(crushbox_sanitized_found 0)
foreach(test IN LISTS crushbox_scenario_tests_TESTS)
  if(test MATCHES "^(resume|sweep|study|stops|from state|run: same scenario|soft: one thread)")
    list(FIND crushbox_sanitized_slow_tests "${test}" sanitized_at)
    if(sanitized_at GREATER -1)
      set_tests_properties("${test}" PROPERTIES LABELS "scenario;slow")
      math(EXPR crushbox_sanitized_found "${crushbox_sanitized_found} + 1")
    else()
      set_tests_properties("${test}" PROPERTIES LABELS "scenario;slow;sanitizer_skip")
    endif()
  else()
    set_tests_properties("${test}" PROPERTIES LABELS scenario)
  endif()
endforeach()
# a test renamed out of the list would leave its family unsanitized without a word
list(LENGTH crushbox_sanitized_slow_tests crushbox_sanitized_wanted)
if(NOT crushbox_sanitized_found EQUAL crushbox_sanitized_wanted)
  message(FATAL_ERROR "tests/test_labels.cmake: ${crushbox_sanitized_found} of the ${crushbox_sanitized_wanted} "
                      "slow tests named for the sanitizer pass are slow scenario tests; a name changed?")
endif()
