// Admin commands received on a port (YARP PortCore::adminBlock, protocol reference §3).
#include "input_unit.h"
#include "output_unit.h"
#include "vtloc/ports/port_core.h"

namespace vtloc::ports {
namespace {

// Admin words compare as vocab32: the first 4 characters of a string or vocab.
std::string word(const Value& v) {
  std::string s = v.asString();
  return s.substr(0, 4);
}

Bottle status(int code, const std::string& text) {
  Bottle b;
  b.addInt32(code);
  b.addString(text);
  return b;
}

Bottle connection_info(const std::string& from, const std::string& to, std::string_view carrier) {
  Bottle b;
  Bottle& f = b.addList();
  f.addString("from");
  f.addString(from);
  Bottle& t = b.addList();
  t.addString("to");
  t.addString(to);
  Bottle& c = b.addList();
  c.addString("carrier");
  c.addString(std::string(carrier));
  return b;
}

}  // namespace

Bottle PortCore::adminCommand(const Bottle& cmd) {
  const std::string op = word(cmd.get(0));
  if (op == "ver") {
    Bottle b;
    b.addVocab32("ver");
    b.addInt32(1);
    b.addInt32(2);
    b.addInt32(3);
    return b;
  }
  if (op == "list") {
    const bool in = word(cmd.get(1)) == "in";
    const std::string who = cmd.get(2).asString();
    Bottle b;
    std::vector<std::string> names = in ? inputNames() : outputNames();
    if (cmd.size() < 3) {
      for (auto& n : names) b.addString(n);
      return b;
    }
    for (auto& n : names) {
      if (n != who) continue;
      if (in) {
        std::string_view carrier = "tcp";
        std::lock_guard<std::mutex> lk(inputs_mutex_);
        for (auto& u : inputs_)
          if (u->ready && !u->done && u->sender == who) carrier = carrier_name(u->carrier);
        return connection_info(who, name_, carrier);
      }
      std::string_view carrier = "tcp";
      {
        std::lock_guard<std::mutex> lk(outputs_mutex_);
        for (auto& u : outputs_)
          if (u->target() == who) carrier = carrier_name(u->carrier());
      }
      return connection_info(name_, who, carrier);
    }
    return b;  // empty: no such connection
  }
  if (op == "add") {
    std::string target = cmd.get(1).asString();
    std::optional<Carrier> carrier;
    if (cmd.size() > 2) {
      carrier = carrier_from_name(cmd.get(2).asString());
      if (!carrier) return status(-1, "Do not know how to connect to " + target + "\r\n");
    }
    std::string why;
    if (addOutput(target, carrier, &why))
      return status(0, "Added connection from " + name_ + " to " + target + "\r\n");
    return status(-1, why + "\r\n");
  }
  if (op == "del") {
    std::string target = cmd.get(1).asString();
    std::string text;
    bool out = removeOutput(target);
    bool in = removeInput(target);
    if (out) text += "Removed connection from " + name_ + " to " + target + "\r\n";
    if (in) text += "Removing connection from " + target + " to " + name_ + "\r\n";
    if (!out && !in)
      return status(-1, "Could not find an outgoing connection to " + target +
                            "\r\nCould not find an incoming connection from " + target + "\r\n");
    return status(0, text);
  }
  if (op == "help") {
    Bottle b;
    b.addVocab32("many");
    b.addString("[help] # give this help");
    b.addString("[ver] # report protocol version information");
    b.addString("[add] $portname # add an output connection");
    b.addString("[del] $portname # remove an input or output connection");
    b.addString("[list] [in] # list input connections");
    b.addString("[list] [out] # list output connections");
    return b;
  }
  return Bottle::fromString("[fail] \"send [help] for list of valid commands\"");
}

}  // namespace vtloc::ports
