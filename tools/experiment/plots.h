#pragma once
// PNG charts of error against time, drawn by VTK's chart classes off-screen. Debian's VTK 9.1
// renders only through X, so without a DISPLAY a private Xvfb (no TCP) is started for the plots
// (vtloc::render::OffscreenDisplay).
#include <memory>
#include <string>
#include <vector>

#include "vtloc/render/offscreen_display.h"

namespace vtloc::experiment {

struct Series {
  std::string name;
  std::vector<double> x, y;
};

/// The display the plots render on (moved to libs/render, shared with vtloc-viewer).
using render::OffscreenDisplay;

/// Line chart written to `path` (PNG). Throws std::runtime_error on failure.
void render_line_chart(const std::string& path, const std::string& title,
                       const std::string& x_label, const std::string& y_label,
                       const std::vector<Series>& series);

}  // namespace vtloc::experiment
