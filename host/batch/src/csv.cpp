// RFC 4180, "Common Format and MIME Type for Comma-Separated Values (CSV) Files", section 2.
#include "rv/batch/csv.hpp"

namespace rv::batch {

std::string csv_field(std::string_view text) {
  // Rule 6: fields holding line breaks, double quotes or commas are enclosed in double quotes.
  if (text.find_first_of(",\"\r\n") == std::string_view::npos)
    return std::string(text);
  // Rule 7: a double quote inside an enclosed field is escaped by another double quote.
  std::string quoted = "\"";
  for (const char c : text) {
    if (c == '"')
      quoted += '"';
    quoted += c;
  }
  quoted += '"';
  return quoted;
}

std::string csv_record(const std::vector<std::string>& fields) {
  // Rule 4: fields separated by commas; rule 1: each record ended by CRLF.
  std::string record;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i > 0)
      record += ',';
    record += csv_field(fields[i]);
  }
  // A lone empty field would make a blank line, which readers skip (pandas does): quote it.
  if (fields.size() == 1 && fields.front().empty())
    record = "\"\"";
  record += "\r\n";
  return record;
}

}  // namespace rv::batch
