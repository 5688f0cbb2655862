// One error type for every parser of external input (the API, profiles,
// mappings, timelines, device replays, glTF): a place and a reason.
// `where` is a JSON pointer ("/aus/AU12"), a line ("line 3") or empty for the
// whole input; what() is "where: reason" ("/: reason" when there is no place),
// with control characters escaped (printable()).
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace facsrig::core {

class ParseError : public std::runtime_error {
 public:
  ParseError(std::string where, std::string reason);
  // A reason that concerns no one place (what() is the reason alone).
  explicit ParseError(std::string reason);
  const std::string& where() const { return where_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string where_, reason_;
};

// `text` made safe for a log line or a terminal: control characters (and DEL)
// become \n, \t, \r, \e or \xHH, so no input can forge a log line or move
// the cursor; at most `max` bytes are kept ("..." marks the cut). Applying it
// twice changes nothing more. Bytes >= 0x80 (UTF-8) pass unchanged.
std::string printable(std::string_view text, std::size_t max = std::string_view::npos);

// `"text"` with printable() applied, for naming a bad value in a message.
std::string quotedText(std::string_view text, std::size_t max = 40);

}  // namespace facsrig::core
