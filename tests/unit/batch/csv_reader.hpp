#pragma once
// Test support: an independent RFC 4180 reader (section 2 grammar: quoted fields may hold
// commas, CRLF and doubled quotes), to read manifest.csv back as a laboratory's tool would.
#include <stdexcept>
#include <string>
#include <vector>

namespace rv::batch::test {

inline std::vector<std::vector<std::string>> read_csv(const std::string& text) {
  std::vector<std::vector<std::string>> records;
  std::vector<std::string> record;
  std::string field;
  bool quoted = false, after_quote = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c != '"') {
        field += c;
      } else if (i + 1 < text.size() && text[i + 1] == '"') {
        field += '"';
        ++i;
      } else {
        quoted = false;
        after_quote = true;
      }
    } else if (c == '"' && field.empty() && !after_quote) {
      quoted = true;
    } else if (c == ',') {
      record.push_back(field);
      field.clear();
      after_quote = false;
    } else if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') {
      record.push_back(field);
      records.push_back(record);
      record.clear();
      field.clear();
      after_quote = false;
      ++i;
    } else if (after_quote || c == '"' || c == '\r' || c == '\n') {
      throw std::runtime_error("malformed CSV at byte " + std::to_string(i));
    } else {
      field += c;
    }
  }
  if (quoted || !field.empty() || !record.empty())
    throw std::runtime_error("CSV does not end with CRLF");
  return records;
}

}  // namespace rv::batch::test
