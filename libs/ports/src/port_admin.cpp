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

// YARP 3.12.3's [help] list, word for word (a real port's reply, captured): yarpmanager and
// users read it; the commands vtloc does not implement ([atch], [dtch], QoS [prop] [set])
// answer [fail] as YARP's do when the feature is off.
Bottle admin_help() {
  Bottle b;
  b.addVocab32("many");
  for (const char* text : {
           "[help]                  # give this help",
           "[ver]                   # report protocol version information",
           "[add] $portname         # add an output connection",
           "[add] $portname $car    # add an output with a given protocol",
           "[del] $portname         # remove an input or output connection",
           "[list] [in]             # list input connections",
           "[list] [out]            # list output connections",
           "[list] [in]  $portname  # give details for input",
           "[list] [out] $portname  # give details for output",
           "[prop] [get]            # get all user-defined port properties",
           "[prop] [get] $prop      # get a user-defined port property (prop, val)",
           "[prop] [set] $prop $val # set a user-defined port property (prop, val)",
           "[prop] [get] $portname  # get Qos properties of a connection to/from a port",
           "[prop] [set] $portname  # set Qos properties of a connection to/from a port",
           "[prop] [get] $cur_port  # get information about current process (e.g., scheduling "
           "priority, pid)",
           "[prop] [set] $cur_port  # set properties of the current process (e.g., scheduling "
           "priority, pid)",
           "[atch] [out] $prop      # attach a portmonitor plug-in to the port's output",
           "[atch] [in]  $prop      # attach a portmonitor plug-in to the port's input",
           "[dtch] [out]            # detach portmonitor plug-in from the port's output",
           "[dtch] [in]             # detach portmonitor plug-in from the port's input",
       })
    b.addString(text);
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
  if (op == "help") return admin_help();
  if (op == "prop") return propertyCommand(cmd);
  return Bottle::fromString("[fail] \"send [help] for list of valid commands\"");
}

}  // namespace vtloc::ports
