#pragma once
// A small HTML document model for run reports (docs/formats/demo-report.md): a title and
// sections, each a heading and a list of blocks (paragraphs, sub-headings, tables with a
// header row, images as relative links with a caption, preformatted text). The writer escapes
// every piece of text, inlines its CSS so that the file stands alone next to the images it
// links, and writes atomically (rv/core/atomic_file.hpp).
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace rv::report {

struct HtmlParagraph {
  std::string text;
};

struct HtmlSubheading {
  std::string text;
};

struct HtmlTable {
  std::string caption{};                         // shown above the table; may be empty
  std::vector<std::string> header{};             // column names
  std::vector<std::vector<std::string>> rows{};  // rows may be shorter than the header
};

struct HtmlImage {
  std::string href;       // relative link from the report's folder, '/'-separated
  std::string caption{};  // shown under the image
};

struct HtmlPreformatted {
  std::string text;
};

using HtmlBlock =
    std::variant<HtmlParagraph, HtmlSubheading, HtmlTable, HtmlImage, HtmlPreformatted>;

struct HtmlSection {
  std::string heading;
  std::string id{};  // HTML anchor, for the table of contents; derived from the heading if empty
  std::vector<HtmlBlock> blocks{};
  // Inputs this section looked for and did not find (paths relative to the run folder), so
  // that a caller can list what a run did not produce without parsing the HTML.
  std::vector<std::string> missing{};

  HtmlSection& paragraph(std::string text);
  HtmlSection& subheading(std::string text);
  HtmlSection& table(HtmlTable table);
  HtmlSection& image(std::string href, std::string caption = {});
  HtmlSection& preformatted(std::string text);
};

struct HtmlDocument {
  std::string title;
  std::vector<HtmlSection> sections{};

  std::size_t image_count() const;
  std::vector<std::string> missing() const;  // every section's missing inputs, in order
};

// Escapes &, <, >, " and ' so that text is safe both as element content and inside a
// double- or single-quoted attribute.
std::string escape_html(std::string_view text);

// Percent-encodes a relative link (RFC 3986 section 2.1): every byte outside the unreserved
// set and '/' becomes %XX, so that spaces, '#', '?' or non-ASCII names still resolve to the
// file. A link that is absolute or has a scheme is refused: the report must stay relocatable.
std::string encode_relative_link(std::string_view href);

// The whole document as one HTML5 page (UTF-8, inline CSS, a table of contents).
std::string render_html(const HtmlDocument& document);

// render_html() written atomically to `destination`.
void write_html(const std::filesystem::path& destination, const HtmlDocument& document);

}  // namespace rv::report
