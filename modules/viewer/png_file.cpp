#include "png_file.h"

#include <unistd.h>
#include <vtkErrorCode.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>

#include <cstring>
#include <stdexcept>
#include <string>
#include <system_error>

namespace vtloc::viewer {

void write_png(vtkImageData* image, const std::filesystem::path& png) {
  // Hidden temporary name (not `"." + string`: GCC 12 -O3 reports a false -Wrestrict on it).
  std::string tmp_name(1, '.');
  tmp_name += png.filename().string();
  tmp_name += ".tmp-";
  tmp_name += std::to_string(::getpid());
  const std::filesystem::path tmp = png.parent_path() / tmp_name;
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(tmp.c_str());
  writer->SetInputData(image);
  writer->Write();
  std::error_code ec;
  if (writer->GetErrorCode() != vtkErrorCode::NoError || !std::filesystem::exists(tmp, ec)) {
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error("cannot write " + png.string() + " (" +
                             vtkErrorCode::GetStringFromErrorCode(writer->GetErrorCode()) + ")");
  }
  std::filesystem::rename(tmp, png, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error("cannot write " + png.string() + ": " + ec.message());
  }
}

void write_png(const ports::ImageRgb& image, const std::filesystem::path& png) {
  if (image.width <= 0 || image.height <= 0)
    throw std::runtime_error("cannot write " + png.string() + ": empty image");
  vtkNew<vtkImageData> data;
  data->SetDimensions(image.width, image.height, 1);
  data->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  const std::size_t row = static_cast<std::size_t>(image.width) * 3;
  auto* out = static_cast<unsigned char*>(data->GetScalarPointer());
  for (int y = 0; y < image.height; ++y)  // VTK's first row is the bottom one
    std::memcpy(out + static_cast<std::size_t>(image.height - 1 - y) * row,
                &image.pixels[static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width)],
                row);
  write_png(data, png);
}

}  // namespace vtloc::viewer
