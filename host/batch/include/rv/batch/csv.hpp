#pragma once
// CSV as RFC 4180 (section 2) defines it, the dialect pandas, R's read.csv and Excel all
// read: fields separated by commas, records ended by CRLF, and a field that holds a comma,
// a double quote, a CR or an LF enclosed in double quotes with every double quote inside
// doubled (rules 5–7).
#include <string>
#include <string_view>
#include <vector>

namespace rv::batch {

// One field, quoted only if it needs to be (RFC 4180 section 2, rules 6 and 7).
std::string csv_field(std::string_view text);

// One record: the fields joined by commas and ended by CRLF (rule 1).
std::string csv_record(const std::vector<std::string>& fields);

}  // namespace rv::batch
