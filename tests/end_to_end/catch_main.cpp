// The Catch2 entry point of the end-to-end tests.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
