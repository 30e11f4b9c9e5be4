// The port commands other than data, admin and close (YARP's PortCoreInputUnit::run and
// PortCore::describe / addOutput / removeOutput / removeInput): '*' describes the port, '?' and
// 'h' list the commands, "/NAME" adds an output, "!NAME" removes one, "~NAME" removes an input.
// The outcome is text lines, written back only on text carriers (as YARP does; on tcp the
// command acts and only the ack goes back).
#include "input_unit.h"
#include "output_unit.h"
#include "vtloc/ports/port_core.h"

namespace vtloc::ports {
namespace {

std::string line(const std::string& text) { return text + "\r\n"; }

std::string commands_help() {
  return line("This is a YARP port.  Here are the commands it responds to:") +
         line("*       Gives a description of this port") +
         line("d       Signals the beginning of input for the port's owner") +
         line(R"(do      The same as "d" except replies should be suppressed ("data-only"))") +
         line("q       Disconnects") + line("r       Reverse connection type to be a reader") +
         line("/port   Requests to send output to /port") +
         line("!/port  Requests to stop sending output to /port") +
         line("~/port  Requests to stop receiving input from /port") +
         line("a       Signals the beginning of an administrative message") +
         line("?       Gives this help");
}

}  // namespace

std::string PortCore::describe() const {
  std::string out = line("This is " + name_ + " at tcp://" + contact_.host + ":" +
                         std::to_string(contact_.port) + "/");
  std::size_t outputs = 0;
  {
    std::lock_guard<std::mutex> lk(outputs_mutex_);
    for (const auto& u : outputs_) {
      if (u->failed()) continue;
      out += line("There is an output connection from " + name_ + " to " + u->target() + " using " +
                  std::string(carrier_name(u->carrier())));
      ++outputs;
    }
  }
  if (outputs == 0) out += line("There are no outgoing connections");
  std::size_t inputs = 0;
  {
    std::lock_guard<std::mutex> lk(inputs_mutex_);
    for (const auto& in : inputs_) {
      if (!in->ready || in->done) continue;
      out += line("There is an input connection from " + in->sender + " to " + name_ + " using " +
                  std::string(carrier_name(in->carrier)));
      ++inputs;
    }
  }
  if (inputs == 0) out += line("There are no incoming connections");
  return out;
}

std::string PortCore::portCommand(const std::string& command) {
  const char key = command.empty() ? '\0' : command[0];
  switch (key) {
    case '*':
      return describe();
    case '?':
    case 'h':
      return commands_help();
    case '/': {
      std::string why;
      if (addOutput(command, std::nullopt, &why))
        return line("Added connection from " + name_ + " to " + command);
      return line(why);
    }
    case '!': {
      const std::string target = command.substr(1);
      if (removeOutput(target)) return line("Removed connection from " + name_ + " to " + target);
      return line("Could not find an outgoing connection to " + target);
    }
    case '~': {
      const std::string source = command.substr(1);
      if (removeInput(source)) return line("Removing connection from " + source + " to " + name_);
      return line("Could not find an incoming connection from " + source);
    }
    case 'r':
      return {};  // over binary carriers the input unit reverses the connection; text: the ack
    default:
      return line("Port command not understood.") +
             line("Type d to send data to the port's owner.") + line("Type ? for help.");
  }
}

}  // namespace vtloc::ports
