// TcpStream and TcpListener on standalone Asio. Reads and writes first try the socket
// without blocking; only when it would block do they wait in the stream's own io_context
// (run_for gives the timeout; a posted close wakes the wait from another thread).
#include "vtloc/ports/tcp_stream.h"

#include <algorithm>
#include <array>
#include <asio.hpp>
#include <cstring>
#include <thread>

#include "vtloc/ports/errors.h"

namespace vtloc::ports {

struct TcpStream::Impl {
  asio::io_context ctx{1};
  asio::ip::tcp::socket socket{ctx};
};

namespace {

constexpr std::size_t kBufferSize = 64 * 1024;

void tune(asio::ip::tcp::socket& s) {
  asio::error_code ec;
  s.set_option(asio::ip::tcp::no_delay(true), ec);
  s.non_blocking(true, ec);
}

// Runs the context until `done` or the timeout; on timeout cancels and throws.
void run_until(asio::io_context& ctx, asio::ip::tcp::socket& s, const bool& done,
               std::chrono::milliseconds timeout, const char* what) {
  ctx.restart();
  if (timeout.count() > 0) {
    ctx.run_for(timeout);
  } else {
    ctx.run();
  }
  if (!done) {
    asio::error_code ec;
    s.cancel(ec);
    ctx.restart();
    ctx.run();
    throw TimeoutError(std::string(what) + " timed out after " + std::to_string(timeout.count()) +
                       " ms");
  }
}

}  // namespace

TcpStream::TcpStream() : impl_(std::make_unique<Impl>()) {}
TcpStream::~TcpStream() = default;

std::unique_ptr<TcpStream> TcpStream::connect(const Endpoint& to, Duration timeout) {
  auto stream = std::make_unique<TcpStream>();
  Impl& im = *stream->impl_;
  asio::error_code ec;
  std::string host = to.host == "localhost" ? "127.0.0.1" : to.host;
  asio::ip::address addr = asio::ip::make_address(host, ec);
  if (ec) {
    asio::ip::tcp::resolver resolver(im.ctx);
    auto results = resolver.resolve(host, std::to_string(to.port), ec);
    if (ec || results.empty())
      throw ConnectionClosed("cannot resolve host '" + to.host + "': " + ec.message());
    addr = results.begin()->endpoint().address();
  }
  bool done = false;
  asio::error_code result;
  im.socket.async_connect(asio::ip::tcp::endpoint(addr, static_cast<unsigned short>(to.port)),
                          [&](const asio::error_code& e) {
                            result = e;
                            done = true;
                          });
  run_until(im.ctx, im.socket, done, timeout, ("connect to " + to.to_string()).c_str());
  if (result)
    throw ConnectionClosed("cannot connect to " + to.to_string() + ": " + result.message());
  tune(im.socket);
  return stream;
}

std::size_t TcpStream::fill() {
  if (buf_.size() < kBufferSize) buf_.resize(kBufferSize);
  if (rpos_ == rend_) rpos_ = rend_ = 0;
  if (rend_ == buf_.size()) {  // compact
    std::memmove(buf_.data(), buf_.data() + rpos_, rend_ - rpos_);
    rend_ -= rpos_;
    rpos_ = 0;
  }
  std::size_t n = read_some(buf_.data() + rend_, buf_.size() - rend_);
  rend_ += n;
  return n;
}

TcpStream::Duration TcpStream::wait_budget(const char* what, bool& by_deadline) const {
  by_deadline = false;
  if (!deadline_) return timeout_;
  const auto left = std::chrono::ceil<Duration>(*deadline_ - std::chrono::steady_clock::now());
  if (left.count() <= 0) throw TimeoutError(std::string(what) + ": deadline passed");
  by_deadline = timeout_.count() <= 0 || left < timeout_;
  return by_deadline ? left : timeout_;
}

std::size_t TcpStream::read_some(char* dst, std::size_t cap) {
  Impl& im = *impl_;
  for (;;) {
    if (close_requested_) throw ConnectionClosed("connection closed locally");
    asio::error_code ec;
    std::size_t n = im.socket.read_some(asio::buffer(dst, cap), ec);
    if (!ec) return n;
    if (ec == asio::error::eof) throw ConnectionClosed("peer closed the connection");
    if (ec != asio::error::would_block && ec != asio::error::try_again)
      throw ConnectionClosed("read failed: " + ec.message());
    bool done = false;
    asio::error_code wait_ec;
    im.socket.async_wait(asio::socket_base::wait_read, [&](const asio::error_code& e) {
      wait_ec = e;
      done = true;
    });
    bool by_deadline = false;
    const Duration budget = wait_budget("read", by_deadline);
    run_until(im.ctx, im.socket, done, budget,
              by_deadline ? "read (the handshake's or message's deadline)" : "read");
    if (close_requested_) throw ConnectionClosed("connection closed locally");
    if (wait_ec) throw ConnectionClosed("read failed: " + wait_ec.message());
  }
}

void TcpStream::read_exact(char* dst, std::size_t n) {
  while (n > 0) {
    if (rpos_ == rend_) {
      if (n >= kBufferSize / 2) {  // large payloads go straight to their destination
        std::size_t k = read_some(dst, n);
        dst += k;
        n -= k;
        continue;
      }
      fill();
    }
    std::size_t k = std::min(n, rend_ - rpos_);
    std::memcpy(dst, buf_.data() + rpos_, k);
    rpos_ += k;
    dst += k;
    n -= k;
  }
}

std::string TcpStream::read_exact(std::size_t n) {
  constexpr std::size_t kFirstChunk = 64 * 1024;
  std::string s;
  while (s.size() < n) {
    // Grow by what has arrived so far (doubling), not by what the peer says will come.
    const std::size_t chunk = std::min(n - s.size(), std::max(kFirstChunk, s.size()));
    const std::size_t at = s.size();
    s.resize(at + chunk);
    read_exact(s.data() + at, chunk);
  }
  return s;
}

void TcpStream::skip(std::size_t n) {
  while (n > 0) {
    if (rpos_ == rend_) fill();
    std::size_t k = std::min(n, rend_ - rpos_);
    rpos_ += k;
    n -= k;
  }
}

std::string TcpStream::read_line(std::size_t max_len) {
  std::string line;
  for (;;) {
    if (rpos_ == rend_) fill();
    const char* begin = buf_.data() + rpos_;
    const char* nl = static_cast<const char*>(std::memchr(begin, '\n', rend_ - rpos_));
    std::size_t k = nl ? static_cast<std::size_t>(nl - begin) : rend_ - rpos_;
    if (line.size() + k > max_len)
      throw ProtocolError("text line longer than " + std::to_string(max_len) + " bytes");
    line.append(begin, k);
    rpos_ += k;
    if (nl) {
      ++rpos_;
      if (!line.empty() && line.back() == '\r') line.pop_back();
      return line;
    }
  }
}

bool TcpStream::wait_readable() {
  if (rpos_ < rend_) return true;
  try {
    fill();
    return true;
  } catch (const ConnectionClosed&) {
    if (close_requested_) throw;
    return false;
  }
}

void TcpStream::write(std::string_view data) { write(data, {}); }

void TcpStream::write(std::string_view a, std::string_view b) {
  Impl& im = *impl_;
  while (!a.empty() || !b.empty()) {
    if (close_requested_) throw ConnectionClosed("connection closed locally");
    std::array<asio::const_buffer, 2> bufs{asio::buffer(a.data(), a.size()),
                                           asio::buffer(b.data(), b.size())};
    asio::error_code ec;
    std::size_t n = im.socket.write_some(bufs, ec);
    if (!ec) {
      std::size_t ka = std::min(n, a.size());
      a.remove_prefix(ka);
      b.remove_prefix(n - ka);
      continue;
    }
    if (ec != asio::error::would_block && ec != asio::error::try_again)
      throw ConnectionClosed("write failed: " + ec.message());
    bool done = false;
    asio::error_code wait_ec;
    im.socket.async_wait(asio::socket_base::wait_write, [&](const asio::error_code& e) {
      wait_ec = e;
      done = true;
    });
    bool by_deadline = false;
    const Duration budget = wait_budget("write", by_deadline);
    run_until(im.ctx, im.socket, done, budget,
              by_deadline ? "write (the handshake's or message's deadline)" : "write");
    if (wait_ec) throw ConnectionClosed("write failed: " + wait_ec.message());
  }
}

std::size_t TcpStream::write_now(std::string_view a, std::string_view b) {
  if (close_requested_) throw ConnectionClosed("connection closed locally");
  std::array<asio::const_buffer, 2> bufs{asio::buffer(a.data(), a.size()),
                                         asio::buffer(b.data(), b.size())};
  asio::error_code ec;
  std::size_t n = impl_->socket.write_some(bufs, ec);
  if (!ec) return n;
  if (ec != asio::error::would_block && ec != asio::error::try_again)
    throw ConnectionClosed("write failed: " + ec.message());
  return 0;
}

bool TcpStream::readable_now(std::size_t n) {
  if (n > kBufferSize) throw std::invalid_argument("readable_now: more bytes than the buffer");
  while (rend_ - rpos_ < n) {
    if (close_requested_) throw ConnectionClosed("connection closed locally");
    if (buf_.size() < kBufferSize) buf_.resize(kBufferSize);
    if (buf_.size() - rpos_ < n || rpos_ == rend_) {  // room for n bytes after rpos_
      std::memmove(buf_.data(), buf_.data() + rpos_, rend_ - rpos_);
      rend_ -= rpos_;
      rpos_ = 0;
    }
    asio::error_code ec;
    std::size_t k =
        impl_->socket.read_some(asio::buffer(buf_.data() + rend_, buf_.size() - rend_), ec);
    if (ec == asio::error::would_block || ec == asio::error::try_again) return false;
    if (ec == asio::error::eof) throw ConnectionClosed("peer closed the connection");
    if (ec) throw ConnectionClosed("read failed: " + ec.message());
    rend_ += k;
  }
  return true;
}

void TcpStream::request_close() {
  close_requested_ = true;
  Impl* im = impl_.get();
  asio::post(im->ctx, [im] {
    asio::error_code ec;
    im->socket.shutdown(asio::ip::tcp::socket::shutdown_both, ec);
    im->socket.cancel(ec);
  });
}

void TcpStream::close() {
  asio::error_code ec;
  impl_->socket.shutdown(asio::ip::tcp::socket::shutdown_both, ec);
  impl_->socket.close(ec);
}

int TcpStream::local_port() const {
  asio::error_code ec;
  auto ep = impl_->socket.local_endpoint(ec);
  return ec ? 0 : ep.port();
}

Endpoint TcpStream::remote() const {
  asio::error_code ec;
  auto ep = impl_->socket.remote_endpoint(ec);
  if (ec) return {"unknown", 0};
  return {ep.address().to_string(), ep.port()};
}

struct TcpListener::Impl {
  asio::io_context ctx{1};
  asio::ip::tcp::acceptor acceptor{ctx};
  std::atomic<bool> closed{false};
};

TcpListener::TcpListener(const std::string& bind_address, int port)
    : impl_(std::make_unique<Impl>()) {
  asio::error_code ec;
  std::string host = bind_address == "localhost" ? "127.0.0.1" : bind_address;
  asio::ip::address addr = asio::ip::make_address(host, ec);
  if (ec) throw std::invalid_argument("bind address '" + bind_address + "' is not an IP address");
  asio::ip::tcp::endpoint ep(addr, static_cast<unsigned short>(port));
  auto& a = impl_->acceptor;
  a.open(ep.protocol(), ec);
  if (!ec) a.set_option(asio::socket_base::reuse_address(true), ec);
  if (!ec) a.bind(ep, ec);
  if (!ec) a.listen(asio::socket_base::max_listen_connections, ec);
  if (ec)
    throw std::runtime_error("cannot listen on " + host + ":" + std::to_string(port) + ": " +
                             ec.message());
  address_ = addr.to_string();
  port_ = a.local_endpoint().port();
}

TcpListener::~TcpListener() { close(); }

std::unique_ptr<TcpStream> TcpListener::accept() {
  for (;;) {
    if (impl_->closed) return nullptr;
    auto stream = std::make_unique<TcpStream>();
    asio::error_code result;
    bool done = false;
    impl_->acceptor.async_accept(stream->impl_->socket, [&](const asio::error_code& e) {
      result = e;
      done = true;
    });
    impl_->ctx.restart();
    while (!done && !impl_->ctx.stopped()) impl_->ctx.run_one();
    if (impl_->closed || !done) return nullptr;
    if (result == asio::error::operation_aborted || result == asio::error::bad_descriptor)
      return nullptr;
    if (result == asio::error::no_descriptors || result == asio::error::no_buffer_space ||
        result == asio::error::no_memory) {
      // Out of descriptors or memory: back off instead of spinning on the pending connection.
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      continue;
    }
    if (result) continue;  // e.g. the peer reset before accept completed
    tune(stream->impl_->socket);
    return stream;
  }
}

void TcpListener::close() {
  if (impl_->closed.exchange(true)) return;
  Impl* im = impl_.get();
  asio::post(im->ctx, [im] {
    asio::error_code ec;
    im->acceptor.close(ec);
  });
}

}  // namespace vtloc::ports
