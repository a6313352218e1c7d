// The HTML writer of rv/report/html_report.hpp. Everything that reaches the page passes
// through escape_html() or encode_relative_link(); nothing is written raw but the fixed
// markup and CSS of this file.
#include "rv/report/html_report.hpp"

#include <algorithm>
#include <cctype>
#include <set>
#include <sstream>
#include <utility>

#include "rv/core/atomic_file.hpp"
#include "rv/core/error.hpp"

namespace rv::report {
namespace {

// Kept short and dependency-free: the report must open from a USB stick without a network.
constexpr std::string_view kCss = R"css(
body { font-family: sans-serif; margin: 2em auto; max-width: 1100px; padding: 0 1em; color: #222; }
h1 { border-bottom: 2px solid #446; padding-bottom: 0.2em; }
h2 { border-bottom: 1px solid #aab; margin-top: 2em; }
h3 { margin-top: 1.4em; }
table { border-collapse: collapse; margin: 0.6em 0 1.2em; font-size: 0.9em; }
caption { text-align: left; font-weight: bold; padding-bottom: 0.3em; }
th, td { border: 1px solid #ccd; padding: 0.2em 0.6em; text-align: left; vertical-align: top; }
th { background: #eef; }
td { font-variant-numeric: tabular-nums; }
tr:nth-child(even) td { background: #f8f8fc; }
figure { margin: 1em 0; }
figure img { max-width: 100%; border: 1px solid #ccd; }
figcaption { font-size: 0.9em; color: #555; }
pre { background: #f4f4f8; padding: 0.6em; overflow-x: auto; }
nav ul { columns: 2; }
.missing { color: #a40; font-style: italic; }
)css";

bool is_unreserved(unsigned char c) {
  return std::isalnum(c) != 0 || c == '-' || c == '.' || c == '_' || c == '~';
}

// An anchor from a heading: lower-case letters and digits, other runs as one '-'.
std::string anchor_from(std::string_view heading) {
  std::string id;
  for (const char ch : heading) {
    const auto c = static_cast<unsigned char>(ch);
    if (std::isalnum(c) != 0 && c < 0x80) {
      id.push_back(static_cast<char>(std::tolower(c)));
    } else if (!id.empty() && id.back() != '-') {
      id.push_back('-');
    }
  }
  while (!id.empty() && id.back() == '-')
    id.pop_back();
  return id.empty() ? std::string("section") : id;
}

void render_table(std::ostringstream& out, const HtmlTable& table) {
  out << "<table>\n";
  if (!table.caption.empty())
    out << "<caption>" << escape_html(table.caption) << "</caption>\n";
  if (!table.header.empty()) {
    out << "<thead><tr>";
    for (const auto& name : table.header)
      out << "<th>" << escape_html(name) << "</th>";
    out << "</tr></thead>\n";
  }
  out << "<tbody>\n";
  const std::size_t columns = table.header.size();
  for (const auto& row : table.rows) {
    out << "<tr>";
    for (const auto& cell : row)
      out << "<td>" << escape_html(cell) << "</td>";
    // Short rows are padded so that the grid stays rectangular.
    for (std::size_t i = row.size(); i < columns; ++i)
      out << "<td></td>";
    out << "</tr>\n";
  }
  out << "</tbody></table>\n";
}

struct BlockWriter {
  std::ostringstream& out;
  void operator()(const HtmlParagraph& p) const { out << "<p>" << escape_html(p.text) << "</p>\n"; }
  void operator()(const HtmlSubheading& h) const {
    out << "<h3>" << escape_html(h.text) << "</h3>\n";
  }
  void operator()(const HtmlTable& t) const { render_table(out, t); }
  void operator()(const HtmlImage& image) const {
    const std::string href = escape_html(encode_relative_link(image.href));
    out << "<figure><a href=\"" << href << "\"><img src=\"" << href << "\" alt=\""
        << escape_html(image.caption.empty() ? image.href : image.caption) << "\"></a>";
    if (!image.caption.empty())
      out << "<figcaption>" << escape_html(image.caption) << "</figcaption>";
    out << "</figure>\n";
  }
  void operator()(const HtmlPreformatted& p) const {
    out << "<pre>" << escape_html(p.text) << "</pre>\n";
  }
};

}  // namespace

HtmlSection& HtmlSection::paragraph(std::string text) {
  blocks.emplace_back(HtmlParagraph{std::move(text)});
  return *this;
}
HtmlSection& HtmlSection::subheading(std::string text) {
  blocks.emplace_back(HtmlSubheading{std::move(text)});
  return *this;
}
HtmlSection& HtmlSection::table(HtmlTable t) {
  blocks.emplace_back(std::move(t));
  return *this;
}
HtmlSection& HtmlSection::image(std::string href, std::string caption) {
  blocks.emplace_back(HtmlImage{std::move(href), std::move(caption)});
  return *this;
}
HtmlSection& HtmlSection::preformatted(std::string text) {
  blocks.emplace_back(HtmlPreformatted{std::move(text)});
  return *this;
}

std::size_t HtmlDocument::image_count() const {
  std::size_t count = 0;
  for (const auto& section : sections)
    count += static_cast<std::size_t>(
        std::count_if(section.blocks.begin(), section.blocks.end(),
                      [](const HtmlBlock& b) { return std::holds_alternative<HtmlImage>(b); }));
  return count;
}

std::vector<std::string> HtmlDocument::missing() const {
  std::vector<std::string> all;
  for (const auto& section : sections)
    all.insert(all.end(), section.missing.begin(), section.missing.end());
  return all;
}

std::string escape_html(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out.push_back(c);
    }
  }
  return out;
}

std::string encode_relative_link(std::string_view href) {
  const auto first_slash = href.find('/');
  const auto colon = href.find(':');
  if (href.empty() || href.front() == '/' || href.front() == '\\' ||
      (colon != std::string_view::npos &&
       (first_slash == std::string_view::npos || colon < first_slash))) {
    throw Error({.field = "href",
                 .expected = "a relative link such as 'bundle/sky.png'",
                 .got = "'" + std::string(href) + "'"},
                "an image link in a report must be relative to the report");
  }
  static constexpr char kHex[] = "0123456789ABCDEF";
  std::string out;
  for (const char ch : href) {
    const auto c = static_cast<unsigned char>(ch);
    if (is_unreserved(c) || c == '/') {
      out.push_back(ch);
    } else {
      out.push_back('%');
      out.push_back(kHex[c >> 4U]);
      out.push_back(kHex[c & 0x0FU]);
    }
  }
  return out;
}

std::string render_html(const HtmlDocument& document) {
  // Anchors must be unique even when two headings read the same.
  std::vector<std::string> ids;
  std::set<std::string> used;
  for (const auto& section : document.sections) {
    std::string id = section.id.empty() ? anchor_from(section.heading) : anchor_from(section.id);
    const std::string base = id;
    for (int n = 2; used.count(id) != 0; ++n)
      id = base + "-" + std::to_string(n);
    used.insert(id);
    ids.push_back(id);
  }

  std::ostringstream out;
  out << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>"
      << escape_html(document.title) << "</title>\n<style>" << kCss
      << "</style>\n</head>\n<body>\n";
  out << "<h1>" << escape_html(document.title) << "</h1>\n";
  if (!document.sections.empty()) {
    out << "<nav><ul>\n";
    for (std::size_t i = 0; i < document.sections.size(); ++i)
      out << "<li><a href=\"#" << ids[i] << "\">" << escape_html(document.sections[i].heading)
          << "</a></li>\n";
    out << "</ul></nav>\n";
  }
  for (std::size_t i = 0; i < document.sections.size(); ++i) {
    const auto& section = document.sections[i];
    out << "<section id=\"" << ids[i] << "\">\n<h2>" << escape_html(section.heading) << "</h2>\n";
    for (const auto& block : section.blocks)
      std::visit(BlockWriter{out}, block);
    if (!section.missing.empty()) {
      out << "<p class=\"missing\">Not produced by this run: ";
      for (std::size_t m = 0; m < section.missing.size(); ++m)
        out << (m == 0 ? "" : ", ") << escape_html(section.missing[m]);
      out << ".</p>\n";
    }
    out << "</section>\n";
  }
  out << "</body>\n</html>\n";
  return out.str();
}

void write_html(const std::filesystem::path& destination, const HtmlDocument& document) {
  write_file_atomically(destination, render_html(document));
}

}  // namespace rv::report
