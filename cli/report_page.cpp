// The report's HTML page (see report_page.hpp).
#include "cli/report_page.hpp"

#include <stdexcept>

namespace vibcon::cli {

namespace {

void replace_all(std::string& s, const std::string& from, const std::string& to) {
  for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) s.replace(at, from.size(), to);
}

}  // namespace

std::string html_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string inline_svg(const std::string& svg_text, const std::string& id_prefix) {
  const size_t start = svg_text.find("<svg");
  const size_t end = svg_text.rfind("</svg>");
  if (start == std::string::npos || end == std::string::npos || end < start)
    throw std::runtime_error("figure: the SVG text holds no <svg> element");
  std::string svg = svg_text.substr(start, end + 6 - start);
  // gnuplot names its point shapes and the canvas with fixed ids in every file.
  for (const char* quote : {"'", "\""}) {
    replace_all(svg, std::string("id=") + quote, std::string("id=") + quote + id_prefix);
    replace_all(svg, std::string("href=") + quote + "#", std::string("href=") + quote + "#" + id_prefix);
  }
  replace_all(svg, "url(#", "url(#" + id_prefix);
  return svg;
}

ReportPage::ReportPage(std::string title) : title_(std::move(title)) {}

void ReportPage::heading(const std::string& text) { body_ += "<h2>" + html_escape(text) + "</h2>\n"; }

void ReportPage::paragraph(const std::string& text) { body_ += "<p>" + html_escape(text) + "</p>\n"; }

void ReportPage::table(const std::vector<std::vector<std::string>>& rows) {
  body_ += "<table>\n";
  for (size_t r = 0; r < rows.size(); ++r) {
    body_ += "<tr>";
    for (const auto& cell : rows[r]) body_ += (r == 0 ? "<th>" : "<td>") + html_escape(cell) + (r == 0 ? "</th>" : "</td>");
    body_ += "</tr>\n";
  }
  body_ += "</table>\n";
}

void ReportPage::figure(const std::string& svg_text, const std::string& caption) {
  ++figures_;
  body_ += "<figure id=\"figure-" + std::to_string(figures_) + "\">\n" +
           inline_svg(svg_text, "f" + std::to_string(figures_) + "-") + "\n<figcaption>Figure " +
           std::to_string(figures_) + ". " + html_escape(caption) + "</figcaption>\n</figure>\n";
}

void ReportPage::json_block(const std::string& id, const std::string& json_text) {
  std::string safe = json_text;
  replace_all(safe, "</", "<\\/");  // a string value can never end the block
  body_ += "<script type=\"application/json\" id=\"" + html_escape(id) + "\">\n" + safe + "\n</script>\n";
}

std::string ReportPage::html() const {
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" + html_escape(title_) +
         "</title>\n<style>\n"
         "body { font-family: 'DejaVu Sans', sans-serif; max-width: 1200px; margin: 2em auto; padding: 0 1em; color: #222; }\n"
         "table { border-collapse: collapse; margin: 0.5em 0 1em; }\n"
         "th, td { border: 1px solid #bbb; padding: 0.2em 0.6em; text-align: left; }\n"
         "th { background: #eee; }\n"
         "figure { margin: 1em 0 2em; }\n"
         "figure svg { width: 100%; height: auto; }\n"
         "figcaption { font-size: 0.9em; color: #444; }\n"
         "</style>\n</head>\n<body>\n<h1>" +
         html_escape(title_) + "</h1>\n" + body_ + "</body>\n</html>\n";
}

}  // namespace vibcon::cli
