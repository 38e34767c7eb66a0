#include "render/html_page.h"

#include <stdexcept>

#include "engine/record/atomic_file.h"

namespace auvsim {
namespace {

// The one look of every page the project writes. System fonts only (no web fonts to fetch).
constexpr std::string_view kStyle = R"css(
:root { --ink: #1d2733; --muted: #5b6b7d; --line: #d5dde6; --sea: #0f4c75; --pass: #1b7f3b;
        --fail: #b3261e; --paper: #f6f8fa; }
* { box-sizing: border-box; }
body { margin: 0; font: 15px/1.45 system-ui, -apple-system, "Segoe UI", Roboto, sans-serif;
       color: var(--ink); background: var(--paper); }
header { background: var(--sea); color: #fff; padding: 18px 28px; }
header h1 { margin: 0; font-size: 24px; font-weight: 600; }
header p { margin: 4px 0 0; opacity: 0.85; }
main { max-width: 1280px; margin: 0 auto; padding: 8px 28px 40px; }
section { background: #fff; border: 1px solid var(--line); border-radius: 6px;
          padding: 12px 20px 16px; margin-top: 18px; }
h2 { margin: 4px 0 10px; font-size: 18px; color: var(--sea); }
table { border-collapse: collapse; margin: 6px 0; }
th, td { border-bottom: 1px solid var(--line); padding: 4px 14px 4px 0; text-align: left;
         vertical-align: top; }
th { color: var(--muted); font-weight: 600; }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
.pass { color: var(--pass); font-weight: 600; }
.fail { color: var(--fail); font-weight: 600; }
.muted { color: var(--muted); }
.figures { display: grid; grid-template-columns: repeat(auto-fill, minmax(420px, 1fr)); gap: 16px; }
figure { margin: 0; }
figure img, figure video { width: 100%; height: auto; border: 1px solid var(--line);
                           background: #fff; }
figcaption { color: var(--muted); font-size: 13px; margin-top: 4px; }
pre { background: var(--paper); border: 1px solid var(--line); padding: 10px; overflow: auto;
      max-height: 420px; font-size: 12px; }
)css";

std::string ToneClass(HtmlCell::Tone tone) {
  switch (tone) {
    case HtmlCell::Tone::kPass:
      return "pass";
    case HtmlCell::Tone::kFail:
      return "fail";
    case HtmlCell::Tone::kMuted:
      return "muted";
    case HtmlCell::Tone::kPlain:
      break;
  }
  return "";
}

std::string CellHtml(const HtmlCell& cell) {
  std::string classes = ToneClass(cell.tone);
  if (cell.numeric) classes += classes.empty() ? "num" : " num";
  std::string html = classes.empty() ? "<td>" : "<td class=\"" + classes + "\">";
  return html + HtmlEscape(cell.text) + "</td>";
}

}  // namespace

std::string HtmlEscape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string HtmlUrlPath(const std::filesystem::path& relative) {
  if (relative.is_absolute()) {
    throw std::invalid_argument("html: path " + relative.string() +
                                " must be relative to the page");
  }
  static constexpr char kHex[] = "0123456789ABCDEF";
  std::string out;
  for (const unsigned char c : relative.generic_string()) {
    const bool unreserved = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') ||
                            (c >= '0' && c <= '9') || c == '-' || c == '_' || c == '.' ||
                            c == '~' || c == '/';
    if (unreserved) {
      out += static_cast<char>(c);
    } else {
      out += '%';
      out += kHex[c >> 4];
      out += kHex[c & 15];
    }
  }
  return out;
}

HtmlPage::HtmlPage(std::string title, std::string subtitle)
    : title_(std::move(title)), subtitle_(std::move(subtitle)) {}

void HtmlPage::CloseFigureGrid() {
  if (in_figure_grid_) body_ += "</div>\n";
  in_figure_grid_ = false;
}

void HtmlPage::Section(std::string_view heading) {
  CloseFigureGrid();
  if (in_section_) body_ += "</section>\n";
  body_ += "<section>\n<h2>" + HtmlEscape(heading) + "</h2>\n";
  in_section_ = true;
}

void HtmlPage::Paragraph(std::string_view text, HtmlCell::Tone tone) {
  CloseFigureGrid();
  const std::string cls = ToneClass(tone);
  body_ += (cls.empty() ? "<p>" : "<p class=\"" + cls + "\">") + HtmlEscape(text) + "</p>\n";
}

void HtmlPage::KeyValues(const std::vector<std::pair<std::string, HtmlCell>>& rows) {
  CloseFigureGrid();
  body_ += "<table>\n";
  for (const auto& [key, value] : rows) {
    body_ += "<tr><th>" + HtmlEscape(key) + "</th>" + CellHtml(value) + "</tr>\n";
  }
  body_ += "</table>\n";
}

void HtmlPage::Table(const std::vector<std::string>& header,
                     const std::vector<std::vector<HtmlCell>>& rows) {
  CloseFigureGrid();
  body_ += "<table>\n<tr>";
  for (const std::string& h : header) body_ += "<th>" + HtmlEscape(h) + "</th>";
  body_ += "</tr>\n";
  for (size_t r = 0; r < rows.size(); ++r) {
    if (rows[r].size() != header.size()) {
      throw std::invalid_argument("html: table row " + std::to_string(r) + " has " +
                                  std::to_string(rows[r].size()) + " cells, the header " +
                                  std::to_string(header.size()));
    }
    body_ += "<tr>";
    for (const HtmlCell& cell : rows[r]) body_ += CellHtml(cell);
    body_ += "</tr>\n";
  }
  body_ += "</table>\n";
}

void HtmlPage::Figure(const std::filesystem::path& src, std::string_view caption) {
  if (!in_figure_grid_) body_ += "<div class=\"figures\">\n";
  in_figure_grid_ = true;
  body_ += "<figure><img src=\"" + HtmlEscape(HtmlUrlPath(src)) + "\" alt=\"" +
           HtmlEscape(caption) + "\" loading=\"eager\"><figcaption>" + HtmlEscape(caption) +
           "</figcaption></figure>\n";
}

void HtmlPage::Video(const std::filesystem::path& src, std::string_view caption) {
  CloseFigureGrid();
  body_ += "<figure><video controls preload=\"auto\" muted src=\"" + HtmlEscape(HtmlUrlPath(src)) +
           "\"></video><figcaption>" + HtmlEscape(caption) + "</figcaption></figure>\n";
}

void HtmlPage::Link(const std::filesystem::path& href, std::string_view text) {
  CloseFigureGrid();
  body_ +=
      "<p><a href=\"" + HtmlEscape(HtmlUrlPath(href)) + "\">" + HtmlEscape(text) + "</a></p>\n";
}

void HtmlPage::Preformatted(std::string_view text) {
  CloseFigureGrid();
  body_ += "<pre>" + HtmlEscape(text) + "</pre>\n";
}

std::string HtmlPage::Render() const {
  std::string html = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  html += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  html += "<title>" + HtmlEscape(title_) + "</title>\n<style>" + std::string(kStyle) +
          "</style>\n</head>\n<body>\n<header><h1>" + HtmlEscape(title_) + "</h1>";
  if (!subtitle_.empty()) html += "<p>" + HtmlEscape(subtitle_) + "</p>";
  html += "</header>\n<main>\n" + body_;
  if (in_figure_grid_) html += "</div>\n";
  if (in_section_) html += "</section>\n";
  html += "</main>\n</body>\n</html>\n";
  return html;
}

void HtmlPage::Write(const std::filesystem::path& file) const {
  WriteFileAtomically(file, Render());
}

}  // namespace auvsim
