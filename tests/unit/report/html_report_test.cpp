// The HTML document model and writer: escaping of every piece of text, relative image links
// only, unique anchors, padded table rows and an atomic write.
#include "rv/report/html_report.hpp"

#include <doctest/doctest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "report_test_support.hpp"
#include "rv/core/error.hpp"

namespace {

using rv::report::HtmlDocument;
using rv::report::HtmlSection;
using rv::report::HtmlTable;

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

std::size_t count_of(const std::string& text, const std::string& needle) {
  std::size_t n = 0;
  for (auto at = text.find(needle); at != std::string::npos;
       at = text.find(needle, at + needle.size()))
    ++n;
  return n;
}

}  // namespace

TEST_CASE(
    "report: html: escape_html escapes the five characters that can break out of text or "
    "attributes") {
  CHECK(rv::report::escape_html("a<b>&\"c\"'d'") == "a&lt;b&gt;&amp;&quot;c&quot;&#39;d&#39;");
  CHECK(rv::report::escape_html("") == "");
  CHECK(rv::report::escape_html("ΔE*ab ± 0.1") == "ΔE*ab ± 0.1");  // UTF-8 passes through untouched
}

TEST_CASE("report: html: encode_relative_link percent-encodes and refuses absolute links") {
  CHECK(rv::report::encode_relative_link("bundle/sky.png") == "bundle/sky.png");
  CHECK(rv::report::encode_relative_link("../a b/c#1?.png") == "../a%20b/c%231%3F.png");
  CHECK(rv::report::encode_relative_link("x\"y.png") == "x%22y.png");
  CHECK_THROWS_AS(rv::report::encode_relative_link("/etc/passwd"), rv::Error);
  CHECK_THROWS_AS(rv::report::encode_relative_link("javascript:alert(1)"), rv::Error);
  CHECK_THROWS_AS(rv::report::encode_relative_link("http://x/y.png"), rv::Error);
  CHECK_THROWS_AS(rv::report::encode_relative_link(""), rv::Error);
  // A colon after the first '/' is part of a file name, not a scheme.
  CHECK(rv::report::encode_relative_link("a/b:c.png") == "a/b%3Ac.png");
}

TEST_CASE(
    "report: html: render_html escapes every text it is given and nothing of its own markup") {
  HtmlDocument doc{.title = "<script>alert('t')</script>"};
  HtmlSection section{.heading = "H & <h>"};
  section.paragraph("p <b>bold</b>")
      .subheading("sub\"")
      .table(HtmlTable{
          .caption = "cap<", .header = {"<k>", "v"}, .rows = {{"<x>", "1 & 2"}, {"short"}}})
      .image("plots/a b.png", "cap \"q\"")
      .preformatted("</pre><script>");
  section.missing = {"x/<y>.json"};
  doc.sections.push_back(section);
  const std::string html = rv::report::render_html(doc);

  CHECK(html.find("<script>") == std::string::npos);
  CHECK(html.find("&lt;script&gt;alert(&#39;t&#39;)&lt;/script&gt;") != std::string::npos);
  CHECK(html.find("<h2>H &amp; &lt;h&gt;</h2>") != std::string::npos);
  CHECK(html.find("<p>p &lt;b&gt;bold&lt;/b&gt;</p>") != std::string::npos);
  CHECK(html.find("<h3>sub&quot;</h3>") != std::string::npos);
  CHECK(html.find("<th>&lt;k&gt;</th>") != std::string::npos);
  CHECK(html.find("<td>1 &amp; 2</td>") != std::string::npos);
  CHECK(html.find("src=\"plots/a%20b.png\"") != std::string::npos);
  CHECK(html.find("<figcaption>cap &quot;q&quot;</figcaption>") != std::string::npos);
  CHECK(html.find("<pre>&lt;/pre&gt;&lt;script&gt;</pre>") != std::string::npos);
  CHECK(html.find("Not produced by this run: x/&lt;y&gt;.json") != std::string::npos);
  // The short row is padded to the header's two columns: "short" and one empty cell.
  CHECK(html.find("<tr><td>short</td><td></td></tr>") != std::string::npos);
  // Self-contained: the CSS is inline and nothing is loaded from elsewhere.
  CHECK(html.find("<style>") != std::string::npos);
  CHECK(html.find("<link") == std::string::npos);
  CHECK(html.find("http") == std::string::npos);
  CHECK(doc.image_count() == 1);
  CHECK(doc.missing() == std::vector<std::string>{"x/<y>.json"});
}

TEST_CASE("report: html: section anchors are unique even when headings repeat") {
  HtmlDocument doc{.title = "t"};
  doc.sections.push_back(HtmlSection{.heading = "Same heading"});
  doc.sections.push_back(HtmlSection{.heading = "Same heading"});
  doc.sections.push_back(HtmlSection{.heading = "?!", .id = ""});
  const std::string html = rv::report::render_html(doc);
  CHECK(count_of(html, "id=\"same-heading\"") == 1);
  CHECK(count_of(html, "id=\"same-heading-2\"") == 1);
  CHECK(count_of(html, "id=\"section\"") == 1);
  CHECK(count_of(html, "<section ") == 3);
}

TEST_CASE("report: html: write_html writes the rendered page atomically and leaves no temporary") {
  rv::report::test::ScratchDir dir;
  HtmlDocument doc{.title = "atomic"};
  doc.sections.push_back(HtmlSection{.heading = "one"});
  const auto path = dir / "report.html";
  rv::report::write_html(path, doc);
  CHECK(read_text(path) == rv::report::render_html(doc));
  CHECK(dir.temporaries().empty());
  // A folder that does not exist is an error, not a silent loss.
  CHECK_THROWS_AS(rv::report::write_html(dir / "no-such-dir" / "r.html", doc), rv::Error);
}
