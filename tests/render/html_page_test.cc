#include "render/html_page.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace auvsim {
namespace {

size_t Count(const std::string& text, const std::string& needle) {
  size_t n = 0;
  for (size_t pos = text.find(needle); pos != std::string::npos; pos = text.find(needle, pos + 1)) {
    ++n;
  }
  return n;
}

TEST(HtmlEscape, EscapesMarkupAndQuotes) {
  EXPECT_EQ(HtmlEscape("a<b>&\"c'"), "a&lt;b&gt;&amp;&quot;c&#39;");
  EXPECT_EQ(HtmlEscape("plain 1.5 m"), "plain 1.5 m");
}

TEST(HtmlUrlPath, PercentEncodesReservedBytesAndRejectsAbsolutePaths) {
  EXPECT_EQ(HtmlUrlPath("plots/path_3d.png"), "plots/path_3d.png");
  EXPECT_EQ(HtmlUrlPath("run #1/a b%.png"), "run%20%231/a%20b%25.png");
  EXPECT_THROW(HtmlUrlPath("/tmp/x.png"), std::invalid_argument);
}

TEST(HtmlPage, EscapesEveryTextAndBalancesSectionsAndFigureGrids) {
  HtmlPage page("world <x>", "a & b");
  page.Section("Outcome");
  page.KeyValues({{"outcome", HtmlCell::Pass("goal <reached>")}, {"fault", HtmlCell::Fail("")}});
  page.Section("Plots");
  page.Figure("plots/a.png", "first");
  page.Figure("plots/b.png", "second \"quoted\"");
  page.Preformatted("<script>alert(1)</script>");
  page.Section("Video");
  page.Video("video.mp4", "chase camera");
  const std::string html = page.Render();

  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(html.find("<title>world &lt;x&gt;</title>"), std::string::npos);
  EXPECT_NE(html.find("<p>a &amp; b</p>"), std::string::npos);
  EXPECT_NE(html.find("<td class=\"pass\">goal &lt;reached&gt;</td>"), std::string::npos);
  EXPECT_NE(html.find("<td class=\"fail\"></td>"), std::string::npos);
  EXPECT_EQ(html.find("<script>"), std::string::npos);  // only ever as escaped text
  EXPECT_NE(html.find("alt=\"second &quot;quoted&quot;\""), std::string::npos);
  // Both figures share one grid, which closes before the log.
  EXPECT_EQ(Count(html, "<div class=\"figures\">"), 1u);
  EXPECT_LT(html.find("</div>"), html.find("<pre>"));
  EXPECT_EQ(Count(html, "<section>"), 3u);
  EXPECT_EQ(Count(html, "</section>"), 3u);
  EXPECT_NE(html.find("<video controls preload=\"auto\" muted src=\"video.mp4\">"),
            std::string::npos);
  // Offline: nothing on the page points at the network.
  EXPECT_EQ(html.find("http://"), std::string::npos);
  EXPECT_EQ(html.find("https://"), std::string::npos);
}

TEST(HtmlPage, TableMarksNumbersAndRejectsRaggedRows) {
  HtmlPage page("t");
  page.Table({"case", "clearance [m]"}, {{"a", HtmlCell::Number("0.42")}});
  EXPECT_NE(page.Render().find("<td class=\"num\">0.42</td>"), std::string::npos);
  EXPECT_THROW(page.Table({"case", "clearance [m]"}, {{"only one"}}), std::invalid_argument);
}

TEST(HtmlPage, WriteProducesTheRenderedFile) {
  const std::filesystem::path file =
      std::filesystem::path(testing::TempDir()) / "html_page_test" / "page.html";
  std::filesystem::create_directories(file.parent_path());
  HtmlPage page("written");
  page.Paragraph("body");
  page.Write(file);
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), page.Render());
}

}  // namespace
}  // namespace auvsim
