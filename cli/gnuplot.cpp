// gnuplot invocation for PNG and SVG output.
#include "cli/gnuplot.hpp"

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "core/input_error.hpp"
#include "core/text_file.hpp"

namespace vibcon::cli {

void require_gnuplot() {
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0)
    throw InputError("plotting needs gnuplot: install the Debian package gnuplot-nox "
                     "(scripts/setup.sh does), or pass --no-plot");
}

PlotFiles render_plot(const std::string& prefix, const std::string& body, int width_px,
                      int height_px, bool with_png) {
  namespace fs = std::filesystem;
  PlotFiles files{with_png ? prefix + ".png" : "", prefix + ".svg"};
  const std::string tmp_png = files.png + ".partial", tmp_svg = files.svg + ".partial";
  const std::string script_path = prefix + ".gp.partial";
  const std::string size = std::to_string(width_px) + "," + std::to_string(height_px);
  const std::string png_part = with_png ? "set terminal pngcairo size " + size + " font 'DejaVu Sans,11'\n" +
                                              "set output '" + tmp_png + "'\n" + body + "\nunset output\n"
                                        : "";
  const std::string script = png_part + "set terminal svg size " + size + " dynamic font 'DejaVu Sans,11'\n" +
                             // The body again, not replot: replot repeats only the last panel of a multiplot.
                             "set output '" + tmp_svg + "'\n" + body + "\nunset output\n";
  write_file_atomically(script_path, script);
  const std::string cmd = "gnuplot '" + script_path + "' 2>'" + prefix + ".gnuplot.log'";
  const int rc = std::system(cmd.c_str());
  std::error_code ec;
  fs::remove(script_path, ec);
  if (rc != 0 || (with_png && !fs::exists(tmp_png)) || !fs::exists(tmp_svg)) {
    fs::remove(tmp_png, ec);
    fs::remove(tmp_svg, ec);
    throw std::runtime_error("gnuplot failed; see " + prefix + ".gnuplot.log");
  }
  fs::remove(prefix + ".gnuplot.log", ec);
  if (with_png) fs::rename(tmp_png, files.png);
  fs::rename(tmp_svg, files.svg);
  return files;
}

}  // namespace vibcon::cli
