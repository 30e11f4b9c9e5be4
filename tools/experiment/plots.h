#pragma once
// PNG charts of error against time, drawn by VTK's chart classes off-screen. Debian's VTK 9.1
// renders only through X, so without a DISPLAY a private Xvfb (no TCP) is started for the plots.
#include <memory>
#include <string>
#include <vector>

namespace vtloc::experiment {

struct Series {
  std::string name;
  std::vector<double> x, y;
};

/// A display for off-screen rendering: the current DISPLAY, or a private Xvfb for its lifetime.
class OffscreenDisplay {
 public:
  OffscreenDisplay();
  ~OffscreenDisplay();
  OffscreenDisplay(const OffscreenDisplay&) = delete;
  OffscreenDisplay& operator=(const OffscreenDisplay&) = delete;
  /// False (with a reason) when there is no display and Xvfb could not be started.
  bool available() const { return available_; }
  const std::string& reason() const { return reason_; }

 private:
  int pid_ = -1;
  bool available_ = false;
  std::string reason_;
};

/// Line chart written to `path` (PNG). Throws std::runtime_error on failure.
void render_line_chart(const std::string& path, const std::string& title,
                       const std::string& x_label, const std::string& y_label,
                       const std::vector<Series>& series);

}  // namespace vtloc::experiment
