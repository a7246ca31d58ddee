// The Catch2 entry point of the frontend tests.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
