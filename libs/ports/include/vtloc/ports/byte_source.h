#pragma once
// A source of bytes for the binary decoders: a memory buffer, or a socket (RPC replies are
// self-delimiting Bottles read straight off the stream).

#include <cstddef>
#include <limits>
#include <string_view>

#include "vtloc/ports/errors.h"

namespace vtloc::ports {

class ByteSource {
 public:
  virtual ~ByteSource() = default;
  // Returns a pointer to the next n bytes (valid until the next call); throws ParseError
  // (or a transport error) when they are not available.
  virtual const char* take(std::size_t n) = 0;
  // An upper bound on the bytes still available (used to reject absurd counts early).
  virtual std::size_t available() const { return std::numeric_limits<std::size_t>::max(); }
  // Bytes consumed so far.
  virtual std::size_t position() const = 0;
};

class MemorySource : public ByteSource {
 public:
  explicit MemorySource(std::string_view bytes) : bytes_(bytes) {}
  const char* take(std::size_t n) override {
    if (n > bytes_.size() - pos_) throw ParseError("binary bottle: truncated input", pos_);
    const char* p = bytes_.data() + pos_;
    pos_ += n;
    return p;
  }
  std::size_t available() const override { return bytes_.size() - pos_; }
  std::size_t position() const override { return pos_; }

 private:
  std::string_view bytes_;
  std::size_t pos_ = 0;
};

}  // namespace vtloc::ports
