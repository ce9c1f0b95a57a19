// Plots through Debian's gnuplot: a script is written, gnuplot renders PNG and SVG to temporary
// names, and both are renamed into place only when gnuplot succeeded (no partial plots).
#pragma once
#include <string>
#include <vector>

namespace vibcon::cli {

// Throws InputError with the package name when gnuplot is not installed, so commands can
// check before they write anything.
void require_gnuplot();

struct PlotFiles {
  std::string png, svg;
};

// `body` is the gnuplot script after the terminal and output lines; `data` files it reads
// must exist. Renders to prefix.png and prefix.svg (the SVG alone without `with_png`; png is
// then empty).
PlotFiles render_plot(const std::string& prefix, const std::string& body, int width_px = 900,
                      int height_px = 640, bool with_png = true);

}  // namespace vibcon::cli
