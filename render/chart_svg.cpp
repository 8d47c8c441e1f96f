#include "chart_svg.h"

#include "atomic_file.h"
#include "markup.h"
#include "shell.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace wap::render {

namespace {

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", v);
  return b;
}

std::string rgb(const std::array<unsigned char, 3>& c) {
  char b[16];
  std::snprintf(b, sizeof b, "#%02x%02x%02x", c[0], c[1], c[2]);
  return b;
}

// Text width estimate for DejaVu Sans (the font the SVG asks for; Debian's default): 0.6 em
// per character is its mean advance, enough to keep labels apart.
double text_width(const std::string& s, double font) {
  std::size_t chars = 0;
  for (unsigned char c : s)
    chars += (c & 0xC0) != 0x80; // count UTF-8 code points, not bytes
  return 0.6 * font * static_cast<double>(chars);
}

struct Ticks {
  std::vector<double> at;
  std::vector<std::string> label;
};

std::string tick_label(double v, double step) {
  if (std::abs(v) < 1e-9 * step)
    v = 0.0; // no "-0"
  char b[32];
  if (step >= 1e5 || step < 1e-4)
    std::snprintf(b, sizeof b, "%g", v);
  else {
    const int decimals = std::max(0, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
    std::snprintf(b, sizeof b, "%.*f", decimals, v);
  }
  return b;
}

// Ticks at 1, 2, 5 x 10^k, about `target` of them, the step raised until neighbouring labels
// keep a gap of one em along the axis (`room` pt; horizontal labels when `horizontal`).
Ticks make_ticks(double lo, double hi, double room, double font, bool horizontal) {
  const double span = hi - lo;
  const double target = std::clamp(room / (horizontal ? 5.0 * font : 2.8 * font), 2.0, 8.0);
  double mag = std::pow(10.0, std::floor(std::log10(span / target)));
  const double mults[] = {1, 2, 5};
  int m = 0;
  while (mults[m] * mag < span / target) {
    if (++m == 3) {
      m = 0;
      mag *= 10;
    }
  }
  for (int guard = 0; guard < 12; ++guard) {
    const double step = mults[m] * mag;
    Ticks t;
    for (double k = std::ceil(lo / step - 1e-9); k * step <= hi + 1e-9 * step; k += 1) {
      t.at.push_back(k * step);
      t.label.push_back(tick_label(k * step, step));
    }
    double widest = 0;
    for (const auto& l : t.label)
      widest = std::max(widest, horizontal ? text_width(l, font) : font);
    const double spacing = room * step / span;
    if (spacing >= widest + font || t.at.size() <= 2)
      return t;
    if (++m == 3) {
      m = 0;
      mag *= 10;
    }
  }
  return {{lo, hi}, {tick_label(lo, span), tick_label(hi, span)}};
}

// A marker of the vtkPlotPoints styles (1 cross, 2 plus, 3 square, 4 circle, 5 diamond)
// centred at (x, y), `r` its half size.
std::string marker(int style, double x, double y, double r, const std::string& colour) {
  std::ostringstream o;
  const std::string stroke = "stroke=\"" + colour + "\" stroke-width=\"" + num(r / 3) + "\"";
  switch (style) {
  case 1:
    o << "<path d=\"M" << num(x - r) << "," << num(y - r) << "L" << num(x + r) << "," << num(y + r)
      << "M" << num(x - r) << "," << num(y + r) << "L" << num(x + r) << "," << num(y - r)
      << "\" fill=\"none\" " << stroke << "/>";
    break;
  case 2:
    o << "<path d=\"M" << num(x - r) << "," << num(y) << "L" << num(x + r) << "," << num(y) << "M"
      << num(x) << "," << num(y - r) << "L" << num(x) << "," << num(y + r) << "\" fill=\"none\" "
      << stroke << "/>";
    break;
  case 4:
    o << "<circle cx=\"" << num(x) << "\" cy=\"" << num(y) << "\" r=\"" << num(r) << "\" fill=\""
      << colour << "\"/>";
    break;
  case 5:
    o << "<path d=\"M" << num(x) << "," << num(y - 1.3 * r) << "L" << num(x + r) << "," << num(y)
      << "L" << num(x) << "," << num(y + 1.3 * r) << "L" << num(x - r) << "," << num(y)
      << "Z\" fill=\"" << colour << "\"/>";
    break;
  default:
    o << "<rect x=\"" << num(x - r) << "\" y=\"" << num(y - r) << "\" width=\"" << num(2 * r)
      << "\" height=\"" << num(2 * r) << "\" fill=\"" << colour << "\"/>";
  }
  return o.str();
}

} // namespace

namespace {
// One chart of W x H pt into `o` (no document around it): the plot's clip path is `clip_id`,
// so several panels can share one SVG. `line_scale` turns the spec's pixel widths into pt.
// `reserve` pt at the top left are kept free of the title (a panel letter).
void panel_svg(std::ostream& o, const FigureSpec& f, double W, double H, double font_pt,
               const std::string& clip_id, double px, double reserve = 0) {
  const double F = font_pt, Ft = 1.1 * font_pt;
  const std::array<double, 2> xr = axis_range(f, true), yr = axis_range(f, false);
  const bool any =
      std::any_of(f.series.begin(), f.series.end(), [](const Series& s) { return !s.x.empty(); });

  // The empty chart's note, wrapped to the width (a rough 0.6 em per character).
  std::vector<std::string> note;
  if (!any) {
    std::istringstream words("(" + f.empty_note + ")");
    std::string line;
    for (std::string w; words >> w;) {
      if (!line.empty() && text_width(line + " " + w, F) > W - 1.5 * F) {
        note.push_back(line);
        line.clear();
      }
      line += (line.empty() ? "" : " ") + w;
    }
    note.push_back(line);
  }
  // A title wider than the figure is set smaller (down to 0.7 of the tick labels' size); bold
  // DejaVu advances ~0.7 em per character, not the 0.6 of text_width.
  auto title_width = [&](double size) { return text_width(f.title, size) * 0.7 / 0.6; };
  const double room = W - reserve - 1.2 * F;
  const double Ftitle =
      f.title.empty() ? Ft : std::max(0.7 * F, std::min(Ft, Ft * room / title_width(Ft)));
  // Margins from the text they hold: the title above, tick labels and axis titles below and
  // to the left. The y ticks are chosen first (their widest label sets the left margin).
  const double top =
      (f.title.empty() ? 0.6 * F : 2.0 * Ft) + 1.2 * F * static_cast<double>(note.size());
  const double bottom = 0.35 * F + 1.25 * F + (f.xlabel.empty() ? 0.3 * F : 1.5 * Ft);
  const double plot_h = std::max(10.0, H - top - bottom);
  const Ticks yt = make_ticks(yr[0], yr[1], plot_h, F, false);
  double widest = 0;
  for (const auto& l : yt.label)
    widest = std::max(widest, text_width(l, F));
  const double left = 0.35 * F + 0.4 * F + widest + (f.ylabel.empty() ? 0.3 * F : 1.5 * Ft);
  // The right margin holds half of the last x tick label when it sits at the axis' end.
  double right = 0.8 * F;
  double plot_w = std::max(10.0, W - left - right);
  Ticks xt = make_ticks(xr[0], xr[1], plot_w, F, true);
  if (!xt.at.empty()) {
    const double overhang = left + (xt.at.back() - xr[0]) / (xr[1] - xr[0]) * plot_w +
                            0.5 * text_width(xt.label.back(), F) + 0.2 * F - W;
    if (overhang > 0) {
      right += overhang;
      plot_w = std::max(10.0, W - left - right);
      xt = make_ticks(xr[0], xr[1], plot_w, F, true);
    }
  }
  const double x0 = left, y0 = top, x1 = left + plot_w, y1 = top + plot_h;
  auto X = [&](double v) { return x0 + (v - xr[0]) / (xr[1] - xr[0]) * plot_w; };
  auto Y = [&](double v) { return y1 - (v - yr[0]) / (yr[1] - yr[0]) * plot_h; };
  o << "<defs><clipPath id=\"" << clip_id << "\"><rect x=\"" << num(x0) << "\" y=\"" << num(y0)
    << "\" width=\"" << num(plot_w) << "\" height=\"" << num(plot_h) << "\"/></clipPath></defs>\n";

  // Grid, then the data (clipped to the plot), then the frame, ticks and text on top.
  o << "<g stroke=\"#e1e1e1\" stroke-width=\"0.5\">";
  for (double v : xt.at)
    o << "<line x1=\"" << num(X(v)) << "\" y1=\"" << num(y0) << "\" x2=\"" << num(X(v))
      << "\" y2=\"" << num(y1) << "\"/>";
  for (double v : yt.at)
    o << "<line x1=\"" << num(x0) << "\" y1=\"" << num(Y(v)) << "\" x2=\"" << num(x1) << "\" y2=\""
      << num(Y(v)) << "\"/>";
  o << "</g>\n<g clip-path=\"url(#" << clip_id << ")\">\n";
  const double mr = 0.28 * F;
  for (const Series& s : f.series) {
    if (s.x.empty())
      continue;
    const std::string c = rgb(s.color);
    if (s.lo.size() == s.x.size() && s.hi.size() == s.x.size()) {
      o << "<g stroke=\"" << c << "\" stroke-width=\"" << num((s.width + 1.0) * px) << "\">";
      for (std::size_t k = 0; k < s.x.size(); ++k)
        o << "<line x1=\"" << num(X(s.x[k])) << "\" y1=\"" << num(Y(s.lo[k])) << "\" x2=\""
          << num(X(s.x[k])) << "\" y2=\"" << num(Y(s.hi[k])) << "\"/>";
      o << "</g>\n";
    }
    if (s.style != Series::Style::points && s.x.size() >= 2) {
      // one path, broken where a value is not finite
      o << "<path fill=\"none\" stroke=\"" << c << "\" stroke-width=\"" << num(s.width * px)
        << "\" stroke-linejoin=\"round\" d=\"";
      bool pen = false;
      for (std::size_t k = 0; k < s.x.size(); ++k) {
        if (!std::isfinite(s.x[k]) || !std::isfinite(s.y[k])) {
          pen = false;
          continue;
        }
        o << (pen ? "L" : "M") << num(X(s.x[k])) << "," << num(Y(s.y[k]));
        pen = true;
      }
      o << "\"/>\n";
    }
    if (s.style != Series::Style::line) {
      for (std::size_t k = 0; k < s.x.size(); ++k)
        if (std::isfinite(s.x[k]) && std::isfinite(s.y[k]))
          o << marker(s.marker, X(s.x[k]), Y(s.y[k]), mr, c);
      o << "\n";
    }
  }
  o << "</g>\n";
  o << "<rect x=\"" << num(x0) << "\" y=\"" << num(y0) << "\" width=\"" << num(plot_w)
    << "\" height=\"" << num(plot_h)
    << "\" fill=\"none\" stroke=\"black\" stroke-width=\"0.6\"/>\n";
  const double tick = 0.35 * F;
  o << "<g stroke=\"black\" stroke-width=\"0.6\">";
  for (double v : xt.at)
    o << "<line x1=\"" << num(X(v)) << "\" y1=\"" << num(y1) << "\" x2=\"" << num(X(v))
      << "\" y2=\"" << num(y1 + tick) << "\"/>";
  for (double v : yt.at)
    o << "<line x1=\"" << num(x0 - tick) << "\" y1=\"" << num(Y(v)) << "\" x2=\"" << num(x0)
      << "\" y2=\"" << num(Y(v)) << "\"/>";
  o << "</g>\n<g font-size=\"" << num(F) << "\" fill=\"black\">\n";
  for (std::size_t k = 0; k < xt.at.size(); ++k)
    o << "<text x=\"" << num(X(xt.at[k])) << "\" y=\"" << num(y1 + tick + 0.95 * F)
      << "\" text-anchor=\"middle\">" << xml_escape(xt.label[k]) << "</text>\n";
  for (std::size_t k = 0; k < yt.at.size(); ++k)
    o << "<text x=\"" << num(x0 - tick - 0.3 * F) << "\" y=\"" << num(Y(yt.at[k]) + 0.35 * F)
      << "\" text-anchor=\"end\">" << xml_escape(yt.label[k]) << "</text>\n";
  o << "</g>\n";
  if (!f.xlabel.empty())
    o << "<text x=\"" << num(0.5 * (x0 + x1)) << "\" y=\"" << num(H - 0.35 * F) << "\" font-size=\""
      << num(Ft) << "\" text-anchor=\"middle\">" << xml_escape(f.xlabel) << "</text>\n";
  if (!f.ylabel.empty()) {
    const double yx = 0.35 * F + Ft * 0.8, yy = 0.5 * (y0 + y1);
    o << "<text x=\"" << num(yx) << "\" y=\"" << num(yy) << "\" font-size=\"" << num(Ft)
      << "\" text-anchor=\"middle\" transform=\"rotate(-90 " << num(yx) << " " << num(yy) << ")\">"
      << xml_escape(f.ylabel) << "</text>\n";
  }
  // centred on the page when the plot's centre would push a wide title off it
  const double tw = title_width(Ftitle);
  const double tx = std::clamp(0.5 * (x0 + x1), reserve + 0.5 * tw + 0.3 * F,
                               std::max(reserve + 0.5 * tw + 0.3 * F, W - 0.5 * tw - 0.3 * F));
  if (!f.title.empty())
    o << "<text x=\"" << num(tx) << "\" y=\"" << num(1.25 * Ft) << "\" font-size=\"" << num(Ftitle)
      << "\" font-weight=\"bold\" text-anchor=\"middle\">" << xml_escape(f.title) << "</text>\n";
  for (std::size_t k = 0; k < note.size(); ++k)
    o << "<text x=\"" << num(0.5 * W) << "\" y=\""
      << num(y0 - 0.5 * F - 1.2 * F * static_cast<double>(note.size() - 1 - k)) << "\" font-size=\""
      << num(F) << "\" text-anchor=\"middle\">" << xml_escape(note[k]) << "</text>\n";

  // Legend: inside the plot, top right (or left), one row per labelled series.
  std::vector<const Series*> entries;
  for (const Series& s : f.series)
    if (!s.label.empty() && !s.x.empty())
      entries.push_back(&s);
  if (f.legend && !entries.empty()) {
    double label_w = 0;
    for (const Series* s : entries)
      label_w = std::max(label_w, text_width(s->label, F));
    const double row = 1.3 * F, sample = 1.8 * F, pad = 0.4 * F;
    const double lw = pad + sample + 0.4 * F + label_w + pad;
    const double lh = pad + row * static_cast<double>(entries.size()) + pad - 0.3 * F;
    const double lx = f.legend_left ? x0 + 0.5 * F : x1 - 0.5 * F - lw, ly = y0 + 0.5 * F;
    o << "<g font-size=\"" << num(F) << "\"><rect x=\"" << num(lx) << "\" y=\"" << num(ly)
      << "\" width=\"" << num(lw) << "\" height=\"" << num(lh)
      << "\" fill=\"white\" fill-opacity=\"0.85\" stroke=\"#999\" stroke-width=\"0.4\"/>\n";
    for (std::size_t k = 0; k < entries.size(); ++k) {
      const Series& s = *entries[k];
      const double cy = ly + pad + row * (static_cast<double>(k) + 0.5) - 0.15 * F;
      const std::string c = rgb(s.color);
      if (s.style != Series::Style::points)
        o << "<line x1=\"" << num(lx + pad) << "\" y1=\"" << num(cy) << "\" x2=\""
          << num(lx + pad + sample) << "\" y2=\"" << num(cy) << "\" stroke=\"" << c
          << "\" stroke-width=\"" << num(s.width * px) << "\"/>";
      if (s.style != Series::Style::line)
        o << marker(s.marker, lx + pad + 0.5 * sample, cy, mr, c);
      o << "<text x=\"" << num(lx + pad + sample + 0.4 * F) << "\" y=\"" << num(cy + 0.35 * F)
        << "\">" << xml_escape(s.label) << "</text>\n";
    }
    o << "</g>\n";
  }
}

std::string document_head(double W, double H, const std::string& title) {
  std::ostringstream o;
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" << num(W)
    << "pt\" height=\"" << num(H) << "pt\" viewBox=\"0 0 " << num(W) << " " << num(H)
    << "\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\">\n"
    << "<title>" << xml_escape(title) << "</title>\n"
    << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  return o.str();
}

// The spec's widths are pixels of a 960-pixel-wide PNG: half a pt each at 7 in, thinning less
// than the figure on a single column (0.35 pt at 3.5 in), so lines stay visible.
double line_scale(double panel_width_pt) {
  return 0.5 * std::clamp(panel_width_pt / 504.0, 0.7, 1.0);
}
} // namespace

std::string figure_svg(const FigureSpec& f, const VectorSize& size) {
  const double W = size.width_pt;
  const double H = size.height_pt > 0 ? size.height_pt
                                      : W * static_cast<double>(f.height) / std::max(1, f.width);
  std::ostringstream o;
  o << document_head(W, H, f.title);
  panel_svg(o, f, W, H, size.font_pt, "plot", line_scale(W));
  o << "</svg>\n";
  return o.str();
}

std::string panels_svg(const std::vector<FigureSpec>& panels, int columns, const VectorSize& size,
                       bool letters) {
  if (panels.empty())
    throw std::invalid_argument("a figure of no panels");
  const int cols = std::clamp(columns, 1, static_cast<int>(panels.size()));
  const int rows = (static_cast<int>(panels.size()) + cols - 1) / cols;
  const double W = size.width_pt, pw = W / cols;
  const FigureSpec& first = panels.front();
  const double ph = size.height_pt > 0
                        ? size.height_pt / rows
                        : pw * static_cast<double>(first.height) / std::max(1, first.width);
  std::ostringstream o;
  std::string title;
  for (const auto& p : panels)
    title += (title.empty() ? "" : "; ") + p.title;
  o << document_head(W, ph * rows, title);
  for (std::size_t k = 0; k < panels.size(); ++k) {
    const double x = pw * static_cast<double>(k % cols), y = ph * static_cast<double>(k / cols);
    o << "<g transform=\"translate(" << num(x) << " " << num(y) << ")\">\n";
    panel_svg(o, panels[k], pw, ph, size.font_pt, "plot" + std::to_string(k), line_scale(pw),
              letters ? 2.4 * size.font_pt : 0.0);
    if (letters)
      o << "<text x=\"" << num(0.3 * size.font_pt) << "\" y=\"" << num(1.25 * size.font_pt)
        << "\" font-size=\"" << num(1.1 * size.font_pt) << "\" font-weight=\"bold\">("
        << static_cast<char>('a' + k % 26) << ")</text>\n";
    o << "</g>\n";
  }
  o << "</svg>\n";
  return o.str();
}

void write_figure_svg(const FigureSpec& f, const VectorSize& size,
                      const std::filesystem::path& svg) {
  write_file_atomic(svg, figure_svg(f, size));
}

namespace {
void rsvg_convert(const std::filesystem::path& svg, const std::filesystem::path& out,
                  const std::string& options) {
  const std::string tmp = out.string() + ".tmp" + out.extension().string();
  const std::string cmd = "rsvg-convert " + options + " -o " + shell_quote(tmp) + " " +
                          shell_quote(svg.string()) + " 2>/dev/null";
  const int rc = std::system(cmd.c_str());
  if (rc != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error("rsvg-convert failed (status " + std::to_string(rc) + ") writing " +
                             out.string() + "; is it installed? (Debian: librsvg2-bin)");
  }
  std::filesystem::rename(tmp, out);
}
} // namespace

void svg_to_pdf(const std::filesystem::path& svg, const std::filesystem::path& pdf) {
  rsvg_convert(svg, pdf, "-f pdf");
}

void svg_to_png(const std::filesystem::path& svg, const std::filesystem::path& png, double dpi) {
  const std::string d = std::to_string(static_cast<int>(std::lround(dpi)));
  rsvg_convert(svg, png, "-f png -b white -d " + d + " -p " + d);
}

void write_figure_pdf(const FigureSpec& f, const VectorSize& size,
                      const std::filesystem::path& pdf) {
  const std::filesystem::path svg = pdf.string() + ".tmp.svg";
  write_figure_svg(f, size, svg);
  try {
    svg_to_pdf(svg, pdf);
  } catch (...) {
    std::filesystem::remove(svg);
    throw;
  }
  std::filesystem::remove(svg);
}

double to_pt(const std::string& text) {
  const auto bad = [&] {
    return std::invalid_argument("'" + text +
                                 "' is not a length: a positive number with in, mm, cm or pt "
                                 "(pt if no unit), e.g. 3.5in, 89mm");
  };
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    throw bad();
  }
  const std::string unit = text.substr(used);
  double scale = 0;
  if (unit.empty() || unit == "pt")
    scale = 1;
  else if (unit == "in")
    scale = 72;
  else if (unit == "mm")
    scale = 72 / 25.4;
  else if (unit == "cm")
    scale = 72 / 2.54;
  if (scale == 0 || !(v > 0) || !std::isfinite(v))
    throw bad();
  return v * scale;
}

double parse_length_pt(const std::string& text) {
  const double pt = to_pt(text);
  if (pt < 36 || pt > 2000)
    throw std::invalid_argument("'" + text + "' is outside [0.5in, 27.7in] (36 to 2000 pt)");
  return pt;
}

} // namespace wap::render

namespace wap::render {

std::string raster_svg(const std::filesystem::path& png, double width_pt) {
  std::ifstream in(png, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // a PNG: the 8-byte signature, then the IHDR chunk with width and height (big-endian)
  if (bytes.size() < 24 || bytes.compare(1, 3, "PNG") != 0 || bytes.compare(12, 4, "IHDR") != 0)
    throw std::runtime_error("cannot read " + png.string() + " as a PNG");
  auto be32 = [&](std::size_t at) {
    std::uint32_t v = 0;
    for (int k = 0; k < 4; ++k)
      v = (v << 8) | static_cast<unsigned char>(bytes[at + k]);
    return static_cast<double>(v);
  };
  const double w = be32(16), h = be32(20);
  if (!(w > 0 && h > 0))
    throw std::runtime_error(png.string() + ": a PNG of no pixels");
  static const char* b64 = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string enc;
  enc.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    std::uint32_t v = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size())
      v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    if (i + 2 < bytes.size())
      v |= static_cast<unsigned char>(bytes[i + 2]);
    enc += b64[(v >> 18) & 63];
    enc += b64[(v >> 12) & 63];
    enc += i + 1 < bytes.size() ? b64[(v >> 6) & 63] : '=';
    enc += i + 2 < bytes.size() ? b64[v & 63] : '=';
  }
  const double H = width_pt * h / w;
  std::ostringstream o;
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" "
       "version=\"1.1\" width=\""
    << num(width_pt) << "pt\" height=\"" << num(H) << "pt\" viewBox=\"0 0 " << num(width_pt) << " "
    << num(H) << "\">\n<image x=\"0\" y=\"0\" width=\"" << num(width_pt) << "\" height=\"" << num(H)
    << "\" preserveAspectRatio=\"none\" xlink:href=\"data:image/png;base64," << enc
    << "\"/>\n</svg>\n";
  return o.str();
}

} // namespace wap::render
