#include "rv/calib/emva_reference.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <memory>
#include <sstream>
#include <utility>

#include "rv/core/error.hpp"

namespace rv::calib {
namespace {

// The subset of Python literals the descriptor data uses: dicts, numbers, quoted strings;
// anything else (numpy `array(...)`, lists) is skipped as an opaque value.
struct PyValue {
  enum class Kind { number, text, dict, opaque } kind = Kind::opaque;
  double number = 0.0;
  std::string text{};
  std::vector<std::pair<PyValue, PyValue>> items{};

  const PyValue* find(std::string_view key) const {
    for (const auto& [k, v] : items)
      if (k.kind == Kind::text && k.text == key)
        return &v;
    return nullptr;
  }
};

class Parser {
 public:
  Parser(std::string_view text, const std::string& file) : text_(text), file_(file) {}

  PyValue parse_document() {
    PyValue value = parse_value(0);
    skip_space();
    if (pos_ != text_.size())
      fail("end of data", "more text");
    return value;
  }

 private:
  [[noreturn]] void fail(const std::string& expected, const std::string& got) const {
    int line = 1;
    for (std::size_t i = 0; i < pos_ && i < text_.size(); ++i)
      line += text_[i] == '\n';
    throw Error({.file = file_, .line = line, .expected = expected, .got = got},
                "malformed EMVA 1288 descriptor data");
  }
  void skip_space() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_])))
      ++pos_;
  }
  std::string here() const {
    return pos_ < text_.size() ? std::string("'") + text_[pos_] + "'" : std::string("end of data");
  }
  char peek() {
    skip_space();
    return pos_ < text_.size() ? text_[pos_] : '\0';
  }
  void expect(char c) {
    if (peek() != c)
      fail(std::string("'") + c + "'", here());
    ++pos_;
  }

  PyValue parse_value(int depth) {
    if (depth > 64)
      fail("nesting of at most 64 levels", "deeper nesting");
    const char c = peek();
    if (c == '{')
      return parse_dict(depth);
    if (c == '\'' || c == '"')
      return parse_string();
    if (c == '-' || c == '+' || c == '.' || std::isdigit(static_cast<unsigned char>(c)))
      return parse_number();
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '[')
      return skip_opaque();
    fail("a value", c == '\0' ? "end of data" : std::string("'") + c + "'");
  }
  PyValue parse_dict(int depth) {
    expect('{');
    PyValue dict;
    dict.kind = PyValue::Kind::dict;
    while (peek() != '}') {
      PyValue key = parse_value(depth + 1);
      expect(':');
      PyValue value = parse_value(depth + 1);
      dict.items.emplace_back(std::move(key), std::move(value));
      if (peek() == ',')
        ++pos_;
      else if (peek() != '}')
        fail("',' or '}'", here());
    }
    ++pos_;
    return dict;
  }
  PyValue parse_string() {
    const char quote = text_[pos_++];
    const std::size_t end = text_.find(quote, pos_);
    if (end == std::string_view::npos)
      fail("a closing quote", "end of data");
    PyValue v;
    v.kind = PyValue::Kind::text;
    v.text = std::string(text_.substr(pos_, end - pos_));
    pos_ = end + 1;
    return v;
  }
  PyValue parse_number() {
    const std::size_t begin = pos_;
    while (pos_ < text_.size() && (std::isalnum(static_cast<unsigned char>(text_[pos_])) ||
                                   text_[pos_] == '.' || text_[pos_] == '-' || text_[pos_] == '+'))
      ++pos_;
    const std::string token(text_.substr(begin, pos_ - begin));
    PyValue v;
    v.kind = PyValue::Kind::number;
    const char* first = token.data() + (token.front() == '+' ? 1 : 0);
    const auto [ptr, ec] = std::from_chars(first, token.data() + token.size(), v.number);
    if (ec != std::errc() || ptr != token.data() + token.size() || !std::isfinite(v.number))
      fail("a finite number", "'" + token + "'");
    return v;
  }
  // A name with a balanced (...) argument list, or a balanced [...] list.
  PyValue skip_opaque() {
    while (pos_ < text_.size() &&
           (std::isalnum(static_cast<unsigned char>(text_[pos_])) || text_[pos_] == '_'))
      ++pos_;
    if (peek() != '(' && peek() != '[')
      return {};
    int level = 0;
    do {
      if (pos_ >= text_.size())
        fail("a closing bracket", "end of data");
      const char c = text_[pos_++];
      if (c == '(' || c == '[' || c == '{')
        ++level;
      else if (c == ')' || c == ']' || c == '}')
        --level;
      else if (c == '\'' || c == '"') {
        const std::size_t end = text_.find(c, pos_);
        if (end == std::string_view::npos)
          fail("a closing quote", "end of data");
        pos_ = end + 1;
      }
    } while (level > 0);
    return {};
  }

  std::string_view text_;
  const std::string& file_;
  std::size_t pos_ = 0;
};

const PyValue& member(const PyValue& dict, std::string_view key, const std::string& file,
                      const std::string& where) {
  const PyValue* v = dict.kind == PyValue::Kind::dict ? dict.find(key) : nullptr;
  if (v == nullptr)
    throw Error(
        {.file = file, .field = where + std::string(key), .expected = "present", .got = "missing"},
        "EMVA 1288 descriptor data incomplete");
  return *v;
}

double number_of(const PyValue& v, const std::string& file, const std::string& field) {
  if (v.kind != PyValue::Kind::number)
    throw Error({.file = file, .field = field, .expected = "a number", .got = "another value"},
                "EMVA 1288 descriptor data malformed");
  return v.number;
}

}  // namespace

EmvaReferenceData parse_emva1288_reference(std::string_view text, const std::string& file) {
  const PyValue root = Parser(text, file).parse_document();
  const PyValue& format = member(root, "format", file, "");
  EmvaReferenceData data;
  data.width =
      static_cast<int>(number_of(member(format, "width", file, "format."), file, "format.width"));
  data.height =
      static_cast<int>(number_of(member(format, "height", file, "format."), file, "format.height"));
  data.bits =
      static_cast<int>(number_of(member(format, "bits", file, "format."), file, "format.bits"));
  if (data.width < 1 || data.height < 1 || data.bits < 1 || data.bits > 32)
    throw Error({.file = file,
                 .field = "format",
                 .expected = "positive width and height, 1–32 bits",
                 .got = std::to_string(data.width) + " × " + std::to_string(data.height) + ", " +
                        std::to_string(data.bits) + " bits"},
                "EMVA 1288 descriptor data malformed");
  const double n = static_cast<double>(data.width) * static_cast<double>(data.height);
  const PyValue& temporal = member(root, "temporal", file, "");
  const PyValue& bright = member(temporal, "bright", file, "temporal.");
  const PyValue& dark = member(temporal, "dark", file, "temporal.");
  data.series.channel = "mono";
  for (const auto& [time_key, photon_dict] : bright.items) {
    const double t_ns = number_of(time_key, file, "temporal.bright key");
    const std::string where = "temporal.bright[" + std::to_string(t_ns) + "]";
    const PyValue* dark_pair = nullptr;
    for (const auto& [k, v] : dark.items)
      if (k.kind == PyValue::Kind::number && k.number == t_ns)
        dark_pair = &v;
    if (dark_pair == nullptr)
      throw Error({.file = file,
                   .field = where,
                   .expected = "a dark pair of the same exposure time",
                   .got = "none"},
                  "EMVA 1288 descriptor data incomplete");
    const double dark_sum =
        number_of(member(*dark_pair, "sum", file, "temporal.dark."), file, "sum");
    const double dark_pvar =
        number_of(member(*dark_pair, "pvar", file, "temporal.dark."), file, "pvar");
    for (const auto& [photon_key, pair] : photon_dict.items) {
      PtcPoint p;
      p.exposure_s = t_ns * 1e-9;
      p.photons_per_pixel = number_of(photon_key, file, where + " photon key");
      p.mean_dn = number_of(member(pair, "sum", file, where + "."), file, "sum") / (2.0 * n);
      p.variance_dn2 = number_of(member(pair, "pvar", file, where + "."), file, "pvar") / (4.0 * n);
      p.dark_mean_dn = dark_sum / (2.0 * n);
      p.dark_variance_dn2 = dark_pvar / (4.0 * n);
      p.pixel_count = static_cast<std::size_t>(n);
      data.series.points.push_back(p);
    }
  }
  if (data.series.points.empty())
    throw Error(
        {.file = file, .field = "temporal.bright", .expected = "at least one step", .got = "none"},
        "EMVA 1288 descriptor data incomplete");
  return data;
}

EmvaReferenceData read_emva1288_reference(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw Error({.file = path.string()}, "cannot open file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_emva1288_reference(text.str(), path.string());
}

}  // namespace rv::calib
