// The JSON difference behind run cache keys, and where the run cache lives by default.
#include <catch2/catch.hpp>

#include <cstdlib>

#include "core/input_error.hpp"
#include "core/json_difference.hpp"
#include "core/run_cache_directory.hpp"

using namespace vibcon;
using nlohmann::json;

TEST_CASE("difference_from keeps only what differs from the reference, recursing into objects", "[core][json]") {
  const json ref = {{"a", 1}, {"b", {{"x", 1.5}, {"y", "s"}}}, {"c", {1, 2}}};
  CHECK(difference_from(ref, ref) == json::object());
  CHECK(difference_from(json{{"a", 2}, {"b", {{"x", 1.5}, {"y", "s"}}}, {"c", {1, 2}}}, ref) == json{{"a", 2}});
  CHECK(difference_from(json{{"a", 1}, {"b", {{"x", 1.5}, {"y", "t"}}}, {"c", {1, 2}}}, ref) ==
        json{{"b", {{"y", "t"}}}});
  // Arrays are values: any change keeps the whole array.
  CHECK(difference_from(json{{"a", 1}, {"c", {1, 3}}}, ref) == json{{"c", {1, 3}}});
  // A member the reference lacks is kept whole, even when it is an object.
  CHECK(difference_from(json{{"new", {{"k", 0}}}}, ref) == json{{"new", {{"k", 0}}}});
  // A number that differs only in its type is the same value (1 and 1.0).
  CHECK(difference_from(json{{"a", 1.0}}, ref) == json::object());
  CHECK(difference_from(json(3), ref) == json(3));
}

TEST_CASE("the run cache is outside the tree: VIBCON_CACHE_DIR, XDG_CACHE_HOME, HOME, in that order", "[core][cache]") {
  const char* keep_home = std::getenv("HOME");
  const std::string home = keep_home ? keep_home : "";
  ::setenv("VIBCON_CACHE_DIR", "/tmp/vibcon-explicit", 1);
  ::setenv("XDG_CACHE_HOME", "/tmp/xdg", 1);
  ::setenv("HOME", "/tmp/home", 1);
  CHECK(default_run_cache_directory() == "/tmp/vibcon-explicit");
  ::setenv("VIBCON_CACHE_DIR", "", 1);  // empty counts as unset
  CHECK(default_run_cache_directory() == "/tmp/xdg/vibcon/dem-runs");
  ::unsetenv("XDG_CACHE_HOME");
  CHECK(default_run_cache_directory() == "/tmp/home/.cache/vibcon/dem-runs");
  CHECK(run_cache_directory_or_default("given") == "given");
  ::unsetenv("HOME");
  CHECK_THROWS_AS(default_run_cache_directory(), InputError);
  ::unsetenv("VIBCON_CACHE_DIR");
  if (keep_home) ::setenv("HOME", home.c_str(), 1);
}
