// Where DEM run caches live when no folder is named: outside the source tree and the install,
// under the user's cache directory ($VIBCON_CACHE_DIR, else $XDG_CACHE_HOME/vibcon/dem-runs,
// else $HOME/.cache/vibcon/dem-runs). The repository keeps datasets and run manifests only.
#pragma once
#include <filesystem>
#include <string>

namespace vibcon {

// InputError when none of the three variables gives a folder.
std::filesystem::path default_run_cache_directory();

// `given` when not empty, else default_run_cache_directory().
std::string run_cache_directory_or_default(const std::string& given);

}  // namespace vibcon
