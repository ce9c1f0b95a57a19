// The part of a JSON object that differs from a reference object: what run cache keys are made
// of, so that a field added later with a default that reproduces the old behaviour leaves
// every existing key as it was.
#pragma once
#include <nlohmann/json.hpp>

namespace vibcon {

// The members of `value` that `reference` lacks or holds with another value, recursing into
// objects present in both; an object member whose every field matches is left out. Values
// that are not objects are returned whole when they differ from the reference.
nlohmann::json difference_from(const nlohmann::json& value, const nlohmann::json& reference);

}  // namespace vibcon
