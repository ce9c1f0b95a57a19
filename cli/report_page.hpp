// One self-contained HTML page: headings, paragraphs, tables and figures whose SVG is inlined
// (no script, no link, nothing fetched), written atomically. What `vibcon report` fills.
#pragma once
#include <string>
#include <vector>

namespace vibcon::cli {

// Text made safe for HTML element content and attribute values.
std::string html_escape(const std::string& text);

// An SVG file's markup ready to sit inside HTML: the XML prolog and doctype dropped, and every
// id (and reference to one) prefixed with `id_prefix`, so that several figures on one page do
// not share ids. std::runtime_error when the text holds no <svg> element.
std::string inline_svg(const std::string& svg_text, const std::string& id_prefix);

class ReportPage {
 public:
  explicit ReportPage(std::string title);
  void heading(const std::string& text);
  void paragraph(const std::string& text);  // plain text, escaped
  // A table of plain-text cells (escaped); the first row is the header.
  void table(const std::vector<std::vector<std::string>>& rows);
  // An inlined SVG figure with its caption (plain text).
  void figure(const std::string& svg_text, const std::string& caption);
  // A block of machine-readable JSON (the provenance), as an inert data block.
  void json_block(const std::string& id, const std::string& json_text);
  std::string html() const;
  int figures() const { return figures_; }

 private:
  std::string title_;
  std::string body_;
  int figures_ = 0;
};

}  // namespace vibcon::cli
