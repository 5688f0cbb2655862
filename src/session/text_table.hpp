// Line-oriented comma-separated text as timelines and OpenFace write it: no
// quoting, cells trimmed, each cell knows its 1-based column so messages can
// point at it ("file:12:7: field AU12L: ...").
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace facsrig::session {

struct TextCell {
  std::string_view text;  // trimmed
  std::size_t column;     // 1-based character column of the cell's first character
};

struct TextLine {
  std::string_view text;  // without the line terminator
  std::size_t number;     // 1-based
  bool terminated;        // ended with '\n' (false only for a last line cut short)
};

// Splits `text` into lines ('\n' or "\r\n").
std::vector<TextLine> splitLines(std::string_view text);
// Splits one line on ',' and trims spaces and tabs around every cell.
std::vector<TextCell> splitCells(std::string_view line);
std::string_view trim(std::string_view s);

// A strict number: the whole cell, finite. Nothing for anything else ("1.5x", "", "nan").
std::optional<double> parseNumber(std::string_view cell);

// Reads a whole timeline or OpenFace file (bounded, regular files only:
// readInputFile); nothing (with *error = "path: reason") when it cannot.
std::optional<std::string> readTextFile(const std::string& path, std::string* error);

// "path:line:column: " for messages.
std::string placeOf(const std::string& name, std::size_t line, std::size_t column = 0);

}  // namespace facsrig::session
