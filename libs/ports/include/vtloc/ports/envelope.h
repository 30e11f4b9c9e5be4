#pragma once
// Envelopes: a value sent beside each message (usually a Stamp, but any Portable, a Bottle of
// fields say). YARP's PortCore::setEnvelope writes the envelope in text mode and cuts it at the
// first byte below 32; the reader parses that text back as the type reads text mode (a Bottle
// from its text, other types through the Bottle of their text form).

#include <concepts>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "vtloc/ports/portable.h"
#include "vtloc/ports/sig_types.h"

namespace vtloc::ports {

// The envelope text of `v`. Throws std::invalid_argument for a type with no text form.
template <Portable T>
std::string envelope_text(const T& v) {
  std::string text;
  if constexpr (std::same_as<T, Stamp>) {
    text = v.toText();
  } else if constexpr (std::same_as<T, Bottle>) {
    text = v.toString();
  } else {
    std::string bytes;
    write_wire(v, bytes, Dialect::yarp3);
    try {
      text = Bottle::fromBinary(bytes, Dialect::yarp3, {}).toString();
    } catch (const std::exception& e) {
      throw std::invalid_argument(std::string("envelope: the value has no text form: ") + e.what());
    }
  }
  for (std::size_t i = 0; i < text.size(); ++i)
    if (static_cast<unsigned char>(text[i]) < 32) return text.substr(0, i);
  return text;
}

// Reads envelope `text` into `v`; false (v unspecified) when there is none or it does not read.
template <Portable T>
bool envelope_from_text(std::string_view text, T& v) {
  if (text.empty()) return false;
  try {
    if constexpr (std::same_as<T, Stamp>) {
      v = Stamp::fromText(text);
    } else if constexpr (std::same_as<T, Bottle>) {
      v = Bottle::fromString(text);
    } else {
      std::string bytes;
      Bottle::fromString(text).appendBinary(bytes, Dialect::yarp3);
      read_wire(v, bytes, Dialect::yarp3, {});
    }
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

// The envelope a port puts on its next writes: a Stamp (which auto-stamping advances: seq+1
// and the time now), the text of any other Portable, or none.
class OutgoingEnvelope {
 public:
  void set(const Stamp& s) {
    stamp_ = s;
    text_.reset();
  }
  template <Portable T>
  void set(const T& v) {
    text_ = envelope_text(v);
    stamp_.reset();
  }
  void clear() {
    stamp_.reset();
    text_.reset();
  }
  void setAutoStamp(bool on) { auto_stamp_ = on; }
  std::string next();  // the text for the next write ("" for none)

 private:
  std::optional<Stamp> stamp_;
  std::optional<std::string> text_;
  bool auto_stamp_ = false;
};

}  // namespace vtloc::ports
