#pragma once
// PNG files as the viewer writes them: through a hidden temporary file in the same directory,
// renamed at the end, so a reader never sees half a file.
#include <filesystem>

#include "vtloc/ports/image.h"

class vtkImageData;

namespace vtloc::viewer {

/// Writes `image` (VTK's rows: bottom row first) to `png`. Throws std::runtime_error.
void write_png(vtkImageData* image, const std::filesystem::path& png);

/// Writes `image` (top row first, as it travels) to `png`. Throws std::runtime_error.
void write_png(const ports::ImageRgb& image, const std::filesystem::path& png);

}  // namespace vtloc::viewer
