// Serving one accepted connection: carrier detection, handshake, then messages until 'q',
// EOF or a protocol error (which drops only this connection, with a logged reason).
#include <unistd.h>

#include "input_unit.h"
#include "text_bottle_reader.h"
#include "vtloc/ports/errors.h"
#include "vtloc/ports/log.h"
#include "vtloc/ports/port_auth.h"
#include "vtloc/ports/port_core.h"

namespace vtloc::ports {

struct InputServer {
  PortCore& core;
  InputUnit& unit;
  TcpStream& s;
  bool handed_over = false;  // reversed ('r') into an output: the stream is not ours to close

  std::string who() const {
    return core.name() + " <- " + (unit.sender.empty() ? s.remote().to_string() : unit.sender);
  }

  // Hands a data message to the port; returns the reply (always one when it is wanted).
  Bottle deliver(Message& msg) {
    Bottle reply;
    if (core.handler_) {
      try {
        core.handler_(msg, msg.wants_reply ? &reply : nullptr);
      } catch (const std::exception& e) {
        log_warn(who() + ": message handler failed: " + e.what());
      }
    }
    return reply;
  }

  Bottle admin(std::string_view object_or_text, bool text) {
    try {
      Bottle cmd = text ? Bottle::fromString(object_or_text, core.opts_.dialect)
                        : Bottle::fromBinary(object_or_text, core.opts_.dialect);
      return core.adminCommand(cmd);
    } catch (const ParseError& e) {
      log_warn(who() + ": malformed admin command: " + e.what());
      return Bottle::fromString("[fail] \"malformed command\"");
    }
  }

  // The deadline of a message whose first byte has arrived.
  void message_started() {
    s.set_deadline(std::chrono::steady_clock::now() + core.opts_.message_timeout);
  }

  // A message above max_message_bytes is read and discarded (never allocated) and the connection
  // kept, so that a YARP sender does not lose its output for good; its sender gets the ack and,
  // if it waits for one, a [fail] reply. Beyond kOversizeDiscardCeiling the connection goes.
  void drop_oversize(const std::string& lengths, std::size_t total, bool acks) {
    // The command block comes first ("D" asks for a reply): read it if it is command-sized.
    const std::size_t first =
        lengths.size() >= 4 ? parse_index_lengths(lengths.substr(0, 4), total) : 0;
    std::string command;
    if (first > 0 && first <= 64) command = s.read_exact(first);
    s.skip(total - command.size());
    s.set_deadline(std::nullopt);
    count_oversize_message();
    const std::string why = "message of " + std::to_string(total) + " bytes exceeds the limit of " +
                            std::to_string(core.opts_.max_message_bytes);
    log_warn(who() + ": " + why + ": dropped (the connection stays)");
    bool wants_reply = false;
    try {
      std::size_t used = 0;
      wants_reply = !command.empty() && parse_port_command(command, used).wants_reply();
    } catch (const ProtocolError&) {
    }
    if (wants_reply) {
      Bottle reply;
      reply.addVocab32("fail");
      reply.addString(why);
      std::string out;
      reply.appendBinary(out, core.opts_.dialect);
      s.write(out);
    }
    if (acks) s.write(encode_ack());
  }

  void serve_binary(Carrier carrier) {
    std::string len4 = s.read_exact(4);
    unit.sender = decode_sender_name(s.read_exact(sender_name_length(len4)));
    core.replaceInputsFrom(unit);
    unit.ready = true;  // listed before the reply, as in serve_text
    s.write(encode_header_reply(core.contact().port));
    s.set_timeout(core.opts_.timeout);
    s.set_deadline(std::nullopt);  // the handshake is over; idle time between messages is free
    const bool acks = carrier == Carrier::tcp;
    for (;;) {
      std::string prefix(kIndexPrefixSize, '\0');
      if (!s.wait_readable()) return;  // EOF between messages: a normal close
      message_started();
      s.read_exact(prefix.data(), prefix.size());
      IndexPrefix ip = parse_index_prefix(prefix);
      const std::string lengths = s.read_exact(ip.lengths_bytes());
      const std::size_t total = parse_index_lengths(lengths, kOversizeDiscardCeiling);
      if (total > core.opts_.max_message_bytes) {
        drop_oversize(lengths, total, acks);
        continue;
      }
      std::string payload = s.read_exact(total);  // consumed whole, even if it will not parse
      s.set_deadline(std::nullopt);
      const BusyGuard busy(unit);
      PortCommand cmd;
      std::size_t used = 0;
      try {
        cmd = parse_port_command(payload, used);
      } catch (const ProtocolError& e) {
        log_warn(who() + ": message ignored: " + e.what());
        if (acks) s.write(encode_ack());
        continue;
      }
      std::string_view object = std::string_view(payload).substr(used);
      if (cmd.ch == 'q') {
        if (acks) s.write(encode_ack());
        return;
      }
      if (cmd.ch == 'a') {
        std::string out;
        admin(object, false).appendBinary(out, core.opts_.dialect);
        s.write(out);
      } else if (cmd.ch == 'r' && reverse(carrier, acks)) {
        return;  // the connection is now one of the port's outputs
      } else if (cmd.ch == 'd' || cmd.ch == 'D') {
        payload.erase(0, used);  // the object, without copying 100 kB clouds again
        Message msg{std::move(payload), cmd.envelope(),  unit.sender, carrier,
                    cmd.wants_reply(),  s.remote().host, std::nullopt};
        Bottle reply = deliver(msg);
        if (msg.raw_reply) {
          s.write(*msg.raw_reply);
        } else if (msg.wants_reply) {
          std::string out;
          reply.appendBinary(out, core.opts_.dialect);  // raw, no index (§2.7)
          s.write(out);
        }
      } else {
        // '*', '?', "/NAME", "!NAME", "~NAME", ...: acted on; their text goes back only on
        // text carriers, as in YARP.
        const std::string outcome = core.portCommand(cmd.text);
        if (outcome.starts_with("Port command not understood"))
          log_warn(who() + ": port command '" + cmd.text + "' not understood");
      }
      if (acks) s.write(encode_ack());
    }
  }

  // 'r' (PortCoreInputUnit): acknowledged, then the peer becomes a reader of this port on the
  // same connection. False (the connection stays an input) when the port takes no outputs.
  bool reverse(Carrier carrier, bool acks) {
    std::shared_ptr<TcpStream> stream = unit.stream;
    const std::string peer = unit.sender.empty() ? s.remote().to_string() : unit.sender;
    std::string why;
    if (!stream || !core.opts_.allow_outputs) {
      log_warn(who() + ": 'r' (reverse the connection) refused: outputs are not allowed here");
      return false;
    }
    if (acks) s.write(encode_ack());
    if (!core.adoptReversedInput(peer, std::move(stream), carrier, &why)) {
      log_warn(who() + ": 'r' (reverse the connection) failed: " + why);
      throw ConnectionClosed("reversal refused");
    }
    handed_over = true;
    log_debug(core.name() + ": connection from " + peer + " reversed into an output");
    return true;
  }

  std::string read_bottle_text() { return read_text_bottle(s, core.opts_.max_message_bytes); }

  void serve_text(Carrier carrier) {
    unit.sender = s.read_line(1000);
    // Listed before the welcome: a peer that asks the port right after it sees itself.
    core.replaceInputsFrom(unit);
    unit.ready = true;
    s.write("Welcome " + unit.sender + "\r\n");
    s.set_timeout(core.opts_.timeout);
    s.set_deadline(std::nullopt);
    const bool acks = carrier == Carrier::text_ack;
    const std::string ack = acks ? "<ACK>\r\n" : "";
    for (;;) {
      s.set_deadline(std::nullopt);
      if (!s.wait_readable()) return;
      message_started();
      std::string line = s.read_line(1000);
      if (line.empty()) continue;
      const BusyGuard busy(unit);
      const char ch = line[0];
      if (ch == 'q') {
        if (acks) s.write("<ACK>\r\n");
        return;
      }
      if (ch == 'a') {
        const std::string text = read_bottle_text();
        s.set_deadline(std::nullopt);
        Bottle reply = admin(text, true);
        s.write(reply.toString() + "\r\n" + ack);
        continue;
      }
      if (ch == 'd' || ch == 'D') {
        std::string text = read_bottle_text();
        s.set_deadline(std::nullopt);
        Message msg{{},          line.size() > 2 ? line.substr(2) : std::string(),
                    unit.sender, carrier,
                    ch == 'd',   s.remote().host,
                    std::nullopt};
        Bottle reply;
        try {
          msg.object = Bottle::fromString(text, core.opts_.dialect).toBinary(core.opts_.dialect);
          reply = deliver(msg);
        } catch (const ParseError& e) {
          log_warn(who() + ": malformed text message ignored: " + e.what());
        }
        // As YARP: the reply goes back on text too (only text_ack adds the <ACK>).
        if (msg.raw_reply)
          s.write(*msg.raw_reply + ack);
        else
          s.write((msg.wants_reply ? text_reply_lines(reply, core.textReplies()) : std::string()) +
                  ack);
        continue;
      }
      s.set_deadline(std::nullopt);
      s.write(core.portCommand(line) + ack);
    }
  }
};

void PortCore::serve(std::shared_ptr<InputUnit> unit) {
  std::shared_ptr<TcpStream> stream = unit->stream;
  TcpStream& s = *stream;
  InputServer server{*this, *unit, s, false};
  unit->tid = static_cast<long>(::gettid());
  try {
    s.set_timeout(opts_.handshake_timeout);
    // The whole handshake within handshake_timeout (a byte per second would pass a per-read one).
    s.set_deadline(std::chrono::steady_clock::now() + opts_.handshake_timeout);
    // With YARP's authentication on, the accepting side speaks first (TcpFace::read).
    PortAuth::process().accepting(s);
    std::string magic(kMagicSize, '\0');
    if (s.wait_readable()) {  // a probe connects and closes without a byte (yarp exists)
      s.read_exact(magic.data(), magic.size());
      std::optional<Carrier> c = carrier_from_magic(magic);
      if (!c) throw ProtocolError("unknown carrier (first bytes are not a YARP header)");
      unit->carrier = *c;
      if (*c == Carrier::name_server) {
        if (!raw_handler_) throw ProtocolError("name-server request sent to a port");
        raw_handler_(s);
      } else if (carrier_is_text(*c)) {
        server.serve_text(*c);
      } else {
        server.serve_binary(*c);
      }
    }
  } catch (const ConnectionClosed& e) {
    if (!s.close_requested()) log_debug(server.who() + ": connection ended: " + e.what());
  } catch (const std::exception& e) {
    log_warn(server.who() + ": dropping connection: " + e.what());
  }
  if (!server.handed_over) s.close();
  {
    // Free the socket and its descriptors now, not when the next connection arrives.
    std::lock_guard<std::mutex> lk(inputs_mutex_);
    unit->done = true;
    unit->stream.reset();
  }
  stream.reset();
  inputEnded();
  reapInputs(false, true);  // the threads of connections that ended before this one
  unit->exited = true;
}

}  // namespace vtloc::ports
