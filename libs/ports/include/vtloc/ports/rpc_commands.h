#pragma once
// One table per module RPC: each command's name, its help line and its handler in one row, so
// the help list and the dispatch can never disagree. help is answered by the table itself and
// the stop words (bye, quit, exit) are left to RFModule::basicRespond.
#include <functional>
#include <string>
#include <vector>

#include "vtloc/ports/bottle.h"

namespace vtloc::ports::rpc {

struct Command {
  std::string name;  ///< the first word that selects it
  std::string help;  ///< one line, "name ARGS: what it does"
  std::function<void(const Bottle& command, Bottle& reply)> handler;
};

class CommandTable {
 public:
  /// Throws std::invalid_argument on an empty or repeated name, a missing handler, or a name
  /// that is help or a stop word (those are answered elsewhere).
  explicit CommandTable(std::vector<Command> commands);

  /// Answers `command` into `reply`: help, one of the table's commands, or [fail] for an
  /// unknown one. Returns false (reply untouched) for a stop word, which the caller passes on to
  /// RFModule::basicRespond.
  bool dispatch(const Bottle& command, Bottle& reply) const;

  /// [many] with "help: this list", each command's help line, and "quit: stop the module".
  void help(Bottle& reply) const;

  const std::vector<Command>& commands() const { return commands_; }

 private:
  std::vector<Command> commands_;
};

}  // namespace vtloc::ports::rpc
