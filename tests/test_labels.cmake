# ctest labels (CMakeLists.txt reads this after the tests doctest discovered): `unit` for the doctest
# unit tests, `scenario` for those that run the real binary, and `slow` for the scenario tests that
# take several seconds each on a two-core machine (runs killed and resumed, sweeps, thread
# comparisons of whole drives), so `ctest -LE slow` is a quick pass while editing.
#
# `sanitizer_skip`: the tests `make test-sanitize` leaves out (`ctest -LE sanitizer_skip`), the
# costliest of those that repeat another test's code path under the sanitizers; each group's comment
# names the sanitized tests that go through that path.
set(crushbox_sanitizer_skipped_tests
    # the box2d checkpoint written and read at other moments: "resume: killed just after a crush" (whose
    # runs write and rebuild from a checkpoint in every preparation stage too), and a resume into the
    # settling stage: "resume: the soft method, killed while settling and just after a crush, ..."
    "resume: killed while settling, the resumed run is the uninterrupted one"
    "resume: killed while compacting"
    "resume: killed while the unloaded bed comes to rest"
    "resume: killed early in the drive"
    "resume: killed late in the drive"
    # the soft checkpoint: "resume: the soft method, killed while settling and just after a crush, ..."
    "resume: the soft method's checkpoint steps change no bit, and its engine is never rebuilt at them"
    # box2d driving from a final.bed (the bed's loads, a held pile in its world): "from state: box2d
    # drives a second pile from the first pile's final.bed, ...", at the default checkpoint steps
    "from state: with box2d rebuilt at every step, the second pile from the first pile's final.bed is the two-pile run's"
    # two threads through crushing: "soft: one thread or two give the same files, byte for byte, on a
    # packed bed ..." (the same threaded force sum; a generated sample's threaded settling and
    # compaction is left unsanitized)
    "soft: one thread or two give the same pile drive, crushes included")
foreach(test IN LISTS crushbox_tests_TESTS)
  set_tests_properties("${test}" PROPERTIES LABELS unit)
endforeach()
set(crushbox_skipped_found 0)
foreach(test IN LISTS crushbox_scenario_tests_TESTS)
  set(labels scenario)
  if(test MATCHES "^(resume|sweep|study|stops|from state|run: same scenario|soft: one thread)")
    list(APPEND labels slow)
  endif()
  list(FIND crushbox_sanitizer_skipped_tests "${test}" skipped_at)
  if(skipped_at GREATER -1)
    list(APPEND labels sanitizer_skip)
    math(EXPR crushbox_skipped_found "${crushbox_skipped_found} + 1")
  endif()
  set_tests_properties("${test}" PROPERTIES LABELS "${labels}")
endforeach()
# a renamed test would be sanitized again without a word (and the pass grow); where the scenario
# tests are not built there is nothing to check
list(LENGTH crushbox_sanitizer_skipped_tests crushbox_skipped_wanted)
if(DEFINED crushbox_scenario_tests_TESTS AND NOT crushbox_skipped_found EQUAL crushbox_skipped_wanted)
  message(FATAL_ERROR "tests/test_labels.cmake: ${crushbox_skipped_found} of the ${crushbox_skipped_wanted} tests "
                      "named for the sanitizer pass to skip are scenario tests; a name changed?")
endif()
