// Catch2 v2 (Debian 12's catch2) or v3, whichever the build found: the tests
// use the macros and Approx, which both provide.
#pragma once

#if __has_include(<catch2/catch_all.hpp>)
#include <catch2/catch_all.hpp>
using Catch::Approx;
#else
#include <catch2/catch.hpp>
#endif
