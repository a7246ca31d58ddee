// The Catch2 main of runtime_tests, alone in its file so that it compiles once.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
