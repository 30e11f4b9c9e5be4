#pragma once
// ByteSource over a TcpStream, for Bottles that are self-delimiting on the stream (RPC replies).
#include <string>

#include "vtloc/ports/byte_source.h"
#include "vtloc/ports/tcp_stream.h"

namespace vtloc::ports {

class StreamSource : public ByteSource {
 public:
  StreamSource(TcpStream& s, std::string prefix) : s_(s), prefix_(std::move(prefix)) {}
  const char* take(std::size_t n) override {
    scratch_.resize(n);
    std::size_t from_prefix = std::min(n, prefix_.size() - ppos_);
    scratch_.replace(0, from_prefix, prefix_, ppos_, from_prefix);
    ppos_ += from_prefix;
    if (n > from_prefix) s_.read_exact(scratch_.data() + from_prefix, n - from_prefix);
    pos_ += n;
    return scratch_.data();
  }
  std::size_t position() const override { return pos_; }

 private:
  TcpStream& s_;
  std::string prefix_;
  std::size_t ppos_ = 0;
  std::string scratch_;
  std::size_t pos_ = 0;
};

}  // namespace vtloc::ports
