#include "chart_svg.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <memory>
#include <sstream>
#include <vtkNew.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>

namespace fs = std::filesystem;
using namespace wap::render;

namespace {
FigureSpec sample() {
  FigureSpec f;
  f.title = "Peak thrust <against> St_w";
  f.xlabel = "St_w";
  f.ylabel = "mean C_T";
  Series a;
  a.label = "curve";
  a.style = Series::Style::line;
  a.color = palette(0);
  for (int k = 0; k <= 50; ++k) {
    a.x.push_back(0.01 * k);
    a.y.push_back(std::pow(0.01 * k, 2) * 4);
  }
  Series b;
  b.label = "points";
  b.style = Series::Style::points;
  b.color = palette(1);
  b.marker = 5;
  b.x = {0.1, 0.2, 0.4};
  b.y = {0.04, 0.17, 0.6};
  b.lo = {0.03, 0.1, 0.5};
  b.hi = {0.05, 0.2, 0.7};
  f.series = {a, b};
  return f;
}

void collect(vtkXMLDataElement* e, const std::string& name, std::vector<vtkXMLDataElement*>& out) {
  if (name == e->GetName())
    out.push_back(e);
  for (int k = 0; k < e->GetNumberOfNestedElements(); ++k)
    collect(e->GetNestedElement(k), name, out);
}

std::string run(const std::string& cmd) {
  std::unique_ptr<FILE, int (*)(FILE*)> p(popen(cmd.c_str(), "r"), pclose);
  std::string out;
  char buf[512];
  while (p && std::fgets(buf, sizeof buf, p.get()))
    out += buf;
  return out;
}
} // namespace

TEST(ChartSvg, IsXmlOfTheRequestedSizeWithTextForTitlesAndTicks) {
  const std::string svg = figure_svg(sample(), {252, 160, 8});
  vtkNew<vtkXMLDataParser> parser;
  std::istringstream in(svg);
  parser->SetStream(&in);
  ASSERT_EQ(parser->Parse(), 1) << svg.substr(0, 400);
  vtkXMLDataElement* root = parser->GetRootElement();
  ASSERT_NE(root, nullptr);
  EXPECT_STREQ(root->GetName(), "svg");
  EXPECT_STREQ(root->GetAttribute("width"), "252.00pt");
  EXPECT_STREQ(root->GetAttribute("height"), "160.00pt");
  std::vector<vtkXMLDataElement*> texts;
  collect(root, "text", texts);
  std::vector<std::string> words;
  for (auto* t : texts)
    words.push_back(t->GetCharacterData() ? t->GetCharacterData() : "");
  auto has = [&](const std::string& w) {
    return std::find(words.begin(), words.end(), w) != words.end();
  };
  EXPECT_TRUE(has("Peak thrust <against> St_w")); // escaped in the file, text when parsed
  EXPECT_TRUE(has("St_w"));
  EXPECT_TRUE(has("mean C_T"));
  EXPECT_TRUE(has("curve"));
  EXPECT_TRUE(has("points"));
  EXPECT_TRUE(has("0.0"));               // a tick label of each axis at least
  EXPECT_GE(texts.size(), 5u + 2u + 2u); // five labels, at least two ticks per axis
  // the data are clipped by a clip path in the same (untransformed) coordinates
  std::vector<vtkXMLDataElement*> clips, groups;
  collect(root, "clipPath", clips);
  ASSERT_EQ(clips.size(), 1u);
  collect(root, "g", groups);
  bool clipped = false;
  for (auto* g : groups)
    if (g->GetAttribute("clip-path") && !g->GetAttribute("transform"))
      clipped = true;
  EXPECT_TRUE(clipped);
}

TEST(ChartSvg, TickLabelsOfASingleColumnFigureDoNotCollide) {
  FigureSpec f = sample();
  f.xrange = {0, 1234.5}; // long labels
  for (auto& s : f.series)
    for (auto& x : s.x)
      x *= 2000;
  const std::string svg = figure_svg(f, {252, 160, 8});
  // x tick labels: text-anchor middle at the bottom; consecutive centres further apart than
  // the wider of the two labels (0.6 em per character) plus half an em
  std::vector<std::pair<double, std::string>> ticks;
  std::istringstream lines(svg);
  std::string line;
  while (std::getline(lines, line))
    if (line.rfind("<text x=", 0) == 0 &&
        line.find("text-anchor=\"middle\">") != std::string::npos &&
        line.find("font-size") == std::string::npos) {
      const double x = std::stod(line.substr(9));
      const auto a = line.find('>') + 1, b = line.find("</text>");
      ticks.emplace_back(x, line.substr(a, b - a));
    }
  ASSERT_GE(ticks.size(), 2u);
  for (std::size_t k = 1; k < ticks.size(); ++k) {
    const double w = 0.6 * 8 * std::max(ticks[k].second.size(), ticks[k - 1].second.size());
    EXPECT_GT(ticks[k].first - ticks[k - 1].first, w + 4) << ticks[k].second;
  }
}

TEST(ChartSvg, PdfHasItsFontsEmbeddedAndTheRequestedWidth) {
  if (std::system("command -v rsvg-convert > /dev/null && command -v pdffonts > /dev/null") != 0)
    GTEST_SKIP() << "rsvg-convert or pdffonts missing (Debian: librsvg2-bin, poppler-utils)";
  const fs::path dir = fs::temp_directory_path() / "wap_chart_svg_test";
  fs::create_directories(dir);
  const fs::path pdf = dir / "f.pdf";
  write_figure_pdf(sample(), {parse_length_pt("3.5in"), 0, 8}, pdf);
  ASSERT_TRUE(fs::exists(pdf));
  EXPECT_FALSE(fs::exists(dir / "f.pdf.tmp.svg"));
  const std::string fonts = run("pdffonts '" + pdf.string() + "'");
  std::istringstream rows(fonts);
  std::string row;
  int n = 0;
  std::getline(rows, row);
  std::getline(rows, row); // header and rule
  while (std::getline(rows, row)) {
    ++n;
    std::istringstream cols(row);
    std::vector<std::string> c;
    for (std::string w; cols >> w;)
      c.push_back(w);
    ASSERT_GE(c.size(), 5u);
    EXPECT_EQ(c[c.size() - 5], "yes") << row; // the emb column
  }
  EXPECT_GE(n, 1) << fonts;
  const std::string info = run("pdfinfo '" + pdf.string() + "'");
  EXPECT_NE(info.find("Page size:       252 x 157.5 pts"), std::string::npos) << info;
  fs::remove_all(dir);
}

TEST(ChartSvg, LengthsParseWithUnitsAndRefuseNonsense) {
  EXPECT_DOUBLE_EQ(parse_length_pt("3.5in"), 252);
  EXPECT_DOUBLE_EQ(parse_length_pt("7in"), 504);
  EXPECT_NEAR(parse_length_pt("89mm"), 252.28, 0.01);
  EXPECT_NEAR(parse_length_pt("8.9cm"), 252.28, 0.01);
  EXPECT_DOUBLE_EQ(parse_length_pt("300pt"), 300);
  EXPECT_DOUBLE_EQ(parse_length_pt("300"), 300);
  for (const char* bad : {"", "in", "3.5 inch", "-3in", "0in", "nanin", "1e9in", "0.1in", "3.5px"})
    EXPECT_THROW(parse_length_pt(bad), std::invalid_argument) << bad;
  // The same syntax without the figure-size range (font sizes use it).
  EXPECT_DOUBLE_EQ(to_pt("8pt"), 8);
  EXPECT_NEAR(to_pt("3mm"), 8.504, 0.001);
  EXPECT_THROW(to_pt("8px"), std::invalid_argument);
}
