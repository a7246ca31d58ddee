// The Catch2 entry point of the codegen tests.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
