#pragma once
// The reply conventions of vtloc's module RPCs, shared by every module: a reply starts with the
// vocab [ok], [fail] (then one string saying why) or [many] (help: one string per line); status
// values are (key value) lists. And the first-word parsing of a command, with RFModule's rule
// for the words that stop a module.
#include <cstdint>
#include <initializer_list>
#include <span>
#include <string>

#include "vtloc/ports/bottle.h"

namespace vtloc::ports::rpc {

/// Clears `reply` and makes it [ok].
void ok(Bottle& reply);
/// Clears `reply` and makes it [fail] "why".
void fail(Bottle& reply, const std::string& why);
/// Clears `reply` and makes it [many] "line" ... .
void many(Bottle& reply, std::span<const char* const> lines);
void many(Bottle& reply, std::initializer_list<const char*> lines);

/// Appends the list (key) and returns it, for values of other shapes (key v1 v2 ...).
Bottle& add_key(Bottle& reply, const std::string& key);
/// Appends the list (key value).
void add_pair(Bottle& reply, const std::string& key, const std::string& value);
void add_pair(Bottle& reply, const std::string& key, const char* value);
void add_pair(Bottle& reply, const std::string& key, double value);
void add_pair(Bottle& reply, const std::string& key, std::int64_t value);
void add_pair(Bottle& reply, const std::string& key, std::uint64_t value);
void add_pair(Bottle& reply, const std::string& key, int value);

/// The command's first word (a string or a vocab), or "" when the command is empty or starts
/// with anything else.
std::string command_word(const Bottle& command);
/// True for the words RFModule::basicRespond answers with [bye] and stops on: bye, and any word
/// starting with quit or exit.
bool is_stop_word(const std::string& word);
/// [fail] for a command no handler knows: the empty command, or "unknown command 'HEAD'" (the
/// head shown at most 40 characters long), both pointing to help.
void fail_unknown(Bottle& reply, const Bottle& command);

}  // namespace vtloc::ports::rpc
