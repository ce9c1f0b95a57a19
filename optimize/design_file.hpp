// Design files (TOML, human-written) for the optimiser: the objective, [variables.NAME] with
// lower / upper / fixed, [constraints], [robust] (gravities, fin-height tolerance) and [search]
// (starts, evaluations, seed). Every key is checked; messages name the file, table and key.
#pragma once
#include <string>
#include <vector>

#include "optimize/design.hpp"
#include "optimize/search.hpp"

namespace vibcon {

// Reads `path` over what p and ss already hold (a key left out keeps its value).
void read_design_file(const std::string& path, DesignProblem& p, SearchSettings& ss);

// The entry of `name` in vars, appended with empty bounds when absent.
DesignVariable& design_variable_entry(std::vector<DesignVariable>& vars, const std::string& name);

}  // namespace vibcon
