#include "vtloc/ports/rpc_commands.h"

#include <set>
#include <stdexcept>

#include "vtloc/ports/rpc_reply.h"

namespace vtloc::ports::rpc {

CommandTable::CommandTable(std::vector<Command> commands) : commands_(std::move(commands)) {
  std::set<std::string> seen;
  for (const Command& c : commands_) {
    if (c.name.empty()) throw std::invalid_argument("rpc command table: a command has no name");
    if (c.name == "help" || is_stop_word(c.name)) {
      throw std::invalid_argument("rpc command table: '" + c.name + "' is answered by the table");
    }
    if (!c.handler)
      throw std::invalid_argument("rpc command table: '" + c.name + "' has no handler");
    if (!seen.insert(c.name).second) {
      throw std::invalid_argument("rpc command table: '" + c.name + "' appears twice");
    }
  }
}

bool CommandTable::dispatch(const Bottle& command, Bottle& reply) const {
  const std::string word = command_word(command);
  if (is_stop_word(word)) return false;
  if (word == "help") {
    help(reply);
    return true;
  }
  for (const Command& c : commands_) {
    if (c.name == word) {
      c.handler(command, reply);
      return true;
    }
  }
  fail_unknown(reply, command);
  return true;
}

void CommandTable::help(Bottle& reply) const {
  reply.clear();
  reply.addVocab32("many");
  reply.addString("help: this list");
  for (const Command& c : commands_) reply.addString(c.help);
  reply.addString("quit: stop the module");
}

}  // namespace vtloc::ports::rpc
