#include "image_message.h"

#include <stdexcept>

namespace vtloc::gtruth_tracker {

void read_wire(ImageMessage& m, std::string_view bytes, ports::Dialect d,
               const ports::BottleLimits& limits) {
  m.error.clear();
  ports::ImageRgb image;
  try {
    ports::read_wire(image, bytes, d, limits);
  } catch (const std::exception& e) {
    m.image.reset();
    m.error = e.what();
    return;
  }
  m.image = std::move(image);
}

void write_wire(const ImageMessage& m, std::string& out, ports::Dialect d) {
  if (!m.image) throw std::invalid_argument("image message: no image to write");
  ports::write_wire(*m.image, out, d);
}

}  // namespace vtloc::gtruth_tracker
