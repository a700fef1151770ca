// The one doctest main of the unit-test executable; every tests/unit/test_*.cpp joins it.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>
