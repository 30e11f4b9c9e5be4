#include "output_unit.h"

#include "stream_source.h"
#include "text_bottle_reader.h"
#include "vtloc/ports/errors.h"
#include "vtloc/ports/log.h"
#include "vtloc/ports/port_auth.h"

namespace vtloc::ports {

namespace {
std::string command_header(char cmd, const std::string& envelope) {
  if (envelope.empty()) return encode_port_command(cmd);
  std::string text(1, cmd);
  text.push_back(' ');
  text += envelope;
  return encode_port_command_text(text);
}
}  // namespace

OutputUnit::OutputUnit(std::string target, Contact contact, Carrier carrier,
                       const PortOptions& opts)
    : target_(std::move(target)), contact_(std::move(contact)), carrier_(carrier), opts_(opts) {}

OutputUnit::~OutputUnit() { stop(); }

void OutputUnit::open(const std::string& sender) {
  stream_ = connect_authenticated({contact_.host, contact_.port}, opts_.connect_timeout);
  stream_->set_timeout(opts_.handshake_timeout);
  if (carrier_is_text(carrier_)) {
    stream_->write(carrier_magic(carrier_) + sender + "\r\n");
    if (carrier_ == Carrier::text_ack) stream_->read_line(1000);  // "Welcome <name>"
  } else {
    stream_->write(carrier_magic(carrier_) + encode_sender_name(sender));
    std::string reply = stream_->read_exact(8);
    if (!is_header_reply(reply)) throw ProtocolError("bad header reply from " + target_);
  }
  stream_->set_timeout(opts_.timeout);
}

void OutputUnit::adopt(std::shared_ptr<TcpStream> stream) {
  stream_ = std::move(stream);
  stream_->set_timeout(opts_.timeout);
}

void OutputUnit::read_ack() {
  auto extra = parse_ack(stream_->read_exact(kAckSize));
  if (!extra) throw ProtocolError("expected an ack from " + target_);
  if (*extra > 0) stream_->skip(std::min<std::size_t>(static_cast<std::size_t>(*extra), 1u << 20));
}

Bottle OutputUnit::read_binary_reply() {
  BottleLimits limits;
  limits.max_bytes = opts_.max_message_bytes;
  for (;;) {
    std::string head = stream_->read_exact(4);
    if (head[0] == 'Y' && head[1] == 'A') {  // a stray ack (tolerated, §2.6): skip it
      stream_->skip(4);
      continue;
    }
    StreamSource src(*stream_, head);
    return read_binary_bottle(src, opts_.dialect, limits);
  }
}

void OutputUnit::send(std::string_view object, const std::string& envelope, Bottle* reply) {
  std::lock_guard<std::timed_mutex> lk(send_mutex_);
  send_locked(object, envelope, reply);
}

void OutputUnit::send_locked(std::string_view object, const std::string& envelope, Bottle* reply) {
  if (!stream_) throw ConnectionClosed("output to " + target_ + " is not open");
  finish_previous();
  const char cmd = reply ? 'd' : 'D';
  if (carrier_is_text(carrier_)) {
    // Text carriers carry Bottle text; other objects cannot go this way.
    Bottle b = Bottle::fromBinary(object, opts_.dialect);
    std::string line(1, cmd);
    if (!envelope.empty()) {
      line.push_back(' ');
      line += envelope;
    }
    line += "\r\n";
    line += b.toString();
    line += "\r\n";
    stream_->write(line);
    if (carrier_ == Carrier::text_ack) {
      if (reply) {
        *reply =
            Bottle::fromString(read_text_bottle(*stream_, opts_.max_message_bytes), opts_.dialect);
      }
      std::string ack = stream_->read_line(1000);
      if (ack != "<ACK>") throw ProtocolError("expected <ACK> from " + target_ + ", got " + ack);
    } else if (reply) {
      throw ProtocolError("the text carrier cannot carry replies (use text_ack)");
    }
    return;
  }
  FramedMessage m = frame_message(command_header(cmd, envelope), object);
  stream_->write(m.head, m.body);
  if (reply) *reply = read_binary_reply();
  if (carrier_ == Carrier::tcp) read_ack();
}

void OutputUnit::fail(const std::exception& e) {
  if (failed_) return;
  failure_ = e.what();
  failed_ = true;
}

void OutputUnit::write_rest() {
  if (!rest_object_) return;
  stream_->write(rest_head_, rest_body_);
  rest_head_.clear();
  rest_body_ = {};
  rest_object_.reset();
}

void OutputUnit::finish_previous() {
  write_rest();
  if (ack_owed_) {
    ack_owed_ = false;
    read_ack();
  }
}

bool OutputUnit::post(std::shared_ptr<const std::string> object, const std::string& envelope) {
  if (!carrier_is_text(carrier_)) return post_direct(std::move(object), envelope);
  std::lock_guard<std::mutex> lk(m_);
  if (busy_ || stopping_ || failed_) return false;
  if (!thread_.joinable()) thread_ = std::thread([this] { background_loop(); });
  pending_ = std::move(object);
  pending_envelope_ = envelope;
  busy_ = true;
  cv_.notify_all();
  return true;
}

bool OutputUnit::post_direct(std::shared_ptr<const std::string> object,
                             const std::string& envelope) {
  // Busy (skip) when another thread uses the connection, the previous message is not fully
  // written, or its ack has not arrived: nothing here waits for the reader.
  std::unique_lock<std::timed_mutex> io(send_mutex_, std::try_to_lock);
  if (!io.owns_lock() || failed_ || !stream_ || rest_object_) return false;
  {
    std::lock_guard<std::mutex> lk(m_);
    if (stopping_) return false;
  }
  try {
    if (ack_owed_) {
      if (!stream_->readable_now(kAckSize)) return false;
      ack_owed_ = false;
      read_ack();
    }
    FramedMessage m = frame_message(command_header('D', envelope), *object);
    const std::size_t n = stream_->write_now(m.head, m.body);
    ack_owed_ = carrier_ == Carrier::tcp;
    if (n == m.head.size() + m.body.size()) return true;
    const std::size_t kh = std::min(n, m.head.size());
    rest_head_ = m.head.substr(kh);
    rest_body_ = m.body.substr(n - kh);  // a view into *object, kept alive below
    rest_object_ = std::move(object);
  } catch (const std::exception& e) {
    fail(e);
    return false;
  }
  std::lock_guard<std::mutex> lk(m_);
  if (stopping_) return true;  // stop() finishes the remainder
  if (!thread_.joinable()) thread_ = std::thread([this] { background_loop(); });
  flush_requested_ = true;
  cv_.notify_all();
  return true;
}

void OutputUnit::wait_idle() {
  {
    std::unique_lock<std::mutex> lk(m_);
    cv_.wait(lk, [&] { return !busy_ || stopping_ || failed_; });
  }
  std::lock_guard<std::timed_mutex> io(send_mutex_);
  if (failed_ || !stream_ || stream_->close_requested()) return;
  try {
    finish_previous();
  } catch (const std::exception& e) {
    fail(e);
  }
}

void OutputUnit::background_loop() {
  std::unique_lock<std::mutex> lk(m_);
  for (;;) {
    cv_.wait(lk, [&] { return pending_ != nullptr || flush_requested_ || stopping_; });
    if (stopping_ && pending_ == nullptr) return;  // stop() finishes a binary remainder
    auto object = std::move(pending_);
    std::string envelope = pending_envelope_;
    flush_requested_ = false;
    lk.unlock();
    {
      std::lock_guard<std::timed_mutex> io(send_mutex_);
      try {
        if (object) {
          send_locked(*object, envelope, nullptr);
        } else if (!failed_) {
          write_rest();  // its ack is read by the next user of the connection
        }
      } catch (const std::exception& e) {
        fail(e);
      }
    }
    lk.lock();
    busy_ = false;
    cv_.notify_all();
    if (failed_) return;
  }
}

void OutputUnit::stop() {
  {
    std::lock_guard<std::mutex> lk(m_);
    if (stopping_) return;
    stopping_ = true;
    cv_.notify_all();
  }
  // Close politely (q, then its ack) if the connection is idle soon; otherwise abort it.
  std::unique_lock<std::timed_mutex> lk(send_mutex_, std::defer_lock);
  if (!lk.try_lock_for(std::chrono::milliseconds(500))) {
    if (stream_) stream_->request_close();
    lk.lock();
  }
  if (stream_ && !failed_ && !stream_->close_requested()) {
    try {
      stream_->set_timeout(std::chrono::milliseconds(500));
      finish_previous();
      if (carrier_is_text(carrier_)) {
        stream_->write("q\r\n");
        if (carrier_ == Carrier::text_ack) stream_->read_line(1000);
      } else {
        stream_->write(encode_quit_message());
        if (carrier_ == Carrier::tcp) read_ack();
      }
    } catch (const std::exception&) {
      // The peer may already be gone; closing anyway.
    }
  }
  if (stream_) stream_->close();
  rest_object_.reset();
  rest_body_ = {};
  ack_owed_ = false;
  lk.unlock();
  if (thread_.joinable()) thread_.join();
}

}  // namespace vtloc::ports
