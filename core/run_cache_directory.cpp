// The default DEM run cache folder.
#include "core/run_cache_directory.hpp"

#include <cstdlib>

#include "core/input_error.hpp"

namespace vibcon {

namespace {
const char* non_empty_env(const char* name) {
  const char* v = std::getenv(name);
  return v && *v ? v : nullptr;
}
}  // namespace

std::filesystem::path default_run_cache_directory() {
  namespace fs = std::filesystem;
  if (const char* v = non_empty_env("VIBCON_CACHE_DIR")) return fs::path(v);
  if (const char* v = non_empty_env("XDG_CACHE_HOME")) return fs::path(v) / "vibcon" / "dem-runs";
  if (const char* v = non_empty_env("HOME")) return fs::path(v) / ".cache" / "vibcon" / "dem-runs";
  throw InputError("run cache: none of VIBCON_CACHE_DIR, XDG_CACHE_HOME and HOME is set; name a folder with --cache");
}

std::string run_cache_directory_or_default(const std::string& given) {
  return given.empty() ? default_run_cache_directory().string() : given;
}

}  // namespace vibcon
