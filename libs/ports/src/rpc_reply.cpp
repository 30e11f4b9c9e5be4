#include "vtloc/ports/rpc_reply.h"

namespace vtloc::ports::rpc {

void ok(Bottle& reply) {
  reply.clear();
  reply.addVocab32("ok");
}

void fail(Bottle& reply, const std::string& why) {
  reply.clear();
  reply.addVocab32("fail");
  reply.addString(why);
}

void many(Bottle& reply, std::span<const char* const> lines) {
  reply.clear();
  reply.addVocab32("many");
  for (const char* line : lines) reply.addString(line);
}

void many(Bottle& reply, std::initializer_list<const char*> lines) {
  many(reply, std::span<const char* const>(lines.begin(), lines.size()));
}

Bottle& add_key(Bottle& reply, const std::string& key) {
  Bottle& l = reply.addList();
  l.addString(key);
  return l;
}

void add_pair(Bottle& reply, const std::string& key, const std::string& value) {
  add_key(reply, key).addString(value);
}
void add_pair(Bottle& reply, const std::string& key, const char* value) {
  add_key(reply, key).addString(value);
}
void add_pair(Bottle& reply, const std::string& key, double value) {
  add_key(reply, key).addFloat64(value);
}
void add_pair(Bottle& reply, const std::string& key, std::int64_t value) {
  add_key(reply, key).addInt64(value);
}
void add_pair(Bottle& reply, const std::string& key, std::uint64_t value) {
  add_key(reply, key).addInt64(static_cast<std::int64_t>(value));
}
void add_pair(Bottle& reply, const std::string& key, int value) {
  add_key(reply, key).addInt64(value);
}

std::string command_word(const Bottle& command) {
  if (command.empty()) return "";
  const Value& head = command.get(0);
  return head.isString() || head.isVocab() ? head.asString() : "";
}

bool is_stop_word(const std::string& word) {
  return word == "bye" || word.rfind("quit", 0) == 0 || word.rfind("exit", 0) == 0;
}

void fail_unknown(Bottle& reply, const Bottle& command) {
  if (command.empty()) {
    fail(reply, "empty command (send help for the list)");
    return;
  }
  fail(reply, "unknown command '" + command.get(0).toString().substr(0, 40) +
                  "' (send help for the list)");
}

}  // namespace vtloc::ports::rpc
