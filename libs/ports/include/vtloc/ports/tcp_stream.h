#pragma once
// A buffered TCP stream with per-operation timeouts, on standalone Asio. Each stream owns its
// io_context and is used by one thread (YARP runs one thread per connection); only
// request_close() may be called from another thread, and it wakes a blocked operation.

#include <atomic>
#include <chrono>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace vtloc::ports {

struct Endpoint {
  std::string host;
  int port = 0;
  std::string to_string() const { return host + ":" + std::to_string(port); }
};

class TcpStream {
 public:
  using Duration = std::chrono::milliseconds;
  static constexpr Duration kNoTimeout{0};

  TcpStream();
  ~TcpStream();
  TcpStream(const TcpStream&) = delete;
  TcpStream& operator=(const TcpStream&) = delete;

  // Connects (throws ConnectionClosed / TimeoutError with the address in the message).
  static std::unique_ptr<TcpStream> connect(const Endpoint& to, Duration timeout);

  void set_timeout(Duration t) { timeout_ = t; }  // for every later read and write; 0 = none
  Duration timeout() const { return timeout_; }
  /// A point in time by which every later read and write must be done (whatever the per-read
  /// timeout): a whole handshake or message, so that a peer sending a byte now and then cannot
  /// hold the connection. nullopt: none. Past it, reads and writes throw TimeoutError.
  void set_deadline(std::optional<std::chrono::steady_clock::time_point> d) { deadline_ = d; }

  // Reads exactly n bytes; throws ConnectionClosed on EOF, TimeoutError on timeout.
  void read_exact(char* dst, std::size_t n);
  // The same into a string that grows with the data received (at most about twice what has
  // arrived), so that a declared length alone never allocates it.
  std::string read_exact(std::size_t n);
  // Discards n bytes.
  void skip(std::size_t n);
  // Reads a line up to '\n' (dropped, and a preceding '\r' too); ProtocolError past max_len.
  std::string read_line(std::size_t max_len = 65536);
  // True when at least one byte can be read; false at EOF (waits under the timeout).
  bool wait_readable();

  void write(std::string_view data);
  void write(std::string_view a, std::string_view b);  // gathered, one syscall when possible
  // Without waiting: writes what the socket takes now and returns how many bytes of a then b
  // went out (0 when it would block). Throws ConnectionClosed on failure.
  std::size_t write_now(std::string_view a, std::string_view b);
  // Without waiting: true when at least n bytes can be read at once (reads what has arrived
  // into the buffer). Throws ConnectionClosed at EOF or on failure.
  bool readable_now(std::size_t n);

  // Thread-safe: marks the stream closed and wakes any blocked operation.
  void request_close();
  bool close_requested() const { return close_requested_.load(); }
  void close();  // owner thread only

  int local_port() const;
  Endpoint remote() const;

 private:
  friend class TcpListener;
  struct Impl;
  std::size_t fill();  // reads more into the buffer; returns bytes added (0 never: throws)
  std::size_t read_some(char* dst, std::size_t cap);  // at least 1 byte, or throws
  // timeout_ bounded by the deadline (by_deadline: the deadline is the nearer one)
  Duration wait_budget(const char* what, bool& by_deadline) const;
  std::unique_ptr<Impl> impl_;
  Duration timeout_ = kNoTimeout;
  std::optional<std::chrono::steady_clock::time_point> deadline_;
  std::atomic<bool> close_requested_{false};
  std::string buf_;
  std::size_t rpos_ = 0;
  std::size_t rend_ = 0;
};

// A listening socket. accept() blocks until a connection arrives or close() is called
// (from any thread), in which case it returns nullptr.
class TcpListener {
 public:
  TcpListener(const std::string& bind_address, int port);  // port 0: the OS picks one
  ~TcpListener();
  TcpListener(const TcpListener&) = delete;
  TcpListener& operator=(const TcpListener&) = delete;

  std::unique_ptr<TcpStream> accept();
  void close();  // thread-safe
  int port() const { return port_; }
  const std::string& address() const { return address_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string address_;
  int port_ = 0;
};

}  // namespace vtloc::ports
