#pragma once
// One self-contained HTML page in the project's look, shared by the run report (report.html)
// and the sweep report: one inline style sheet, no script, no network, no CDN; images and
// videos are referenced by paths relative to the page so the folder can be moved or archived.
// Every text passed in is escaped here; callers never build markup by hand.
//
//   HtmlPage page("circle_3d", "REMUS 100 around three ellipsoids");
//   page.Section("Outcome");
//   page.KeyValues({{"outcome", HtmlCell::Pass("goal reached")}, {"duration", "60.0 s"}});
//   page.Section("Plots");
//   page.Figure("plots/path_3d.png", "3-D path with the obstacles");
//   page.Write(run_dir / "report.html");

#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace auvsim {

// "<", ">", "&", '"' and "'" as entities (safe in text and in quoted attribute values).
std::string HtmlEscape(std::string_view text);
// A relative path as a URL path for src/href: '/' separators, every byte outside the unreserved
// set percent-encoded (so "#", "?", "%" and spaces in file names keep working).
std::string HtmlUrlPath(const std::filesystem::path& relative);

// A table cell: text, and how it should look (a pass/fail tone, numbers right-aligned).
struct HtmlCell {
  enum class Tone { kPlain, kPass, kFail, kMuted };
  std::string text;
  Tone tone = Tone::kPlain;
  bool numeric = false;

  HtmlCell() = default;
  HtmlCell(std::string text_) : text(std::move(text_)) {}  // NOLINT: plain text is the common case
  HtmlCell(const char* text_) : text(text_) {}             // NOLINT
  HtmlCell(std::string text_, Tone tone_, bool numeric_ = false)
      : text(std::move(text_)), tone(tone_), numeric(numeric_) {}
  static HtmlCell Pass(std::string text) { return {std::move(text), Tone::kPass}; }
  static HtmlCell Fail(std::string text) { return {std::move(text), Tone::kFail}; }
  static HtmlCell Number(std::string text) { return {std::move(text), Tone::kPlain, true}; }
};

class HtmlPage {
 public:
  // The title is the page's <title> and <h1>; the subtitle (may be empty) a line under it.
  explicit HtmlPage(std::string title, std::string subtitle = "");

  // Starts a <section> with an <h2>; the previous section (if any) is closed.
  void Section(std::string_view heading);
  void Paragraph(std::string_view text, HtmlCell::Tone tone = HtmlCell::Tone::kPlain);
  // A two-column table without a header row.
  void KeyValues(const std::vector<std::pair<std::string, HtmlCell>>& rows);
  // A table with a header row; every row must have header.size() cells
  // (std::invalid_argument otherwise).
  void Table(const std::vector<std::string>& header,
             const std::vector<std::vector<HtmlCell>>& rows);
  // An image (relative path) with its caption, in a grid with its neighbouring figures.
  void Figure(const std::filesystem::path& src, std::string_view caption);
  // An H.264/MP4 video with controls, with its caption.
  void Video(const std::filesystem::path& src, std::string_view caption);
  // A link to a file of the folder (relative path).
  void Link(const std::filesystem::path& href, std::string_view text);
  // Preformatted text (a log), scrollable.
  void Preformatted(std::string_view text);

  // The whole document.
  std::string Render() const;
  // Writes Render() atomically (no half-written page). Throws std::runtime_error on failure.
  void Write(const std::filesystem::path& file) const;

 private:
  void CloseFigureGrid();

  std::string title_, subtitle_;
  std::string body_;
  bool in_section_ = false;
  bool in_figure_grid_ = false;
};

}  // namespace auvsim
