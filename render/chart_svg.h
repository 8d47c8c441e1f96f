#pragma once
// The report's charts as vector graphics for papers: SVG written directly from the FigureSpec
// (text as <text>, lines and markers as paths, the data clipped in the same coordinates),
// and PDF converted from it by rsvg-convert (Debian: librsvg2-bin), which embeds the font
// subsets. VTK 9.1's own exporters were tried and not used: vtkSVGExporter on a vtkChartXY
// puts the data polylines in a transformed group whose clip path is in screen coordinates
// (the lines are clipped away and their strokes scaled), and vtkPDFExporter neither embeds
// its Helvetica nor strokes polylines (it fills them). docs/report.md.
#include "chart.h"

#include <filesystem>
#include <string>
#include <vector>

namespace wap::render {

struct VectorSize {
  double width_pt = 504; // 7 in: a double column
  double height_pt = 0;  // 0: the FigureSpec's aspect ratio
  double font_pt = 9;    // tick labels and legend; titles 1.1x
};

// The figure as an SVG document of width_pt x height_pt.
std::string figure_svg(const FigureSpec& f, const VectorSize& size);
// Several charts in one SVG, `columns` across, row by row, each of width_pt / columns (the
// height: height_pt over the rows, or the first spec's aspect ratio), lettered (a), (b), …
std::string panels_svg(const std::vector<FigureSpec>& panels, int columns, const VectorSize& size,
                       bool letters = true);
// Writes the SVG; throws std::runtime_error if the file cannot be written.
void write_figure_svg(const FigureSpec& f, const VectorSize& size,
                      const std::filesystem::path& svg);
// Writes the PDF (through a temporary SVG and rsvg-convert); throws std::runtime_error, with
// what to install, if rsvg-convert is missing or fails.
void write_figure_pdf(const FigureSpec& f, const VectorSize& size,
                      const std::filesystem::path& pdf);
// An SVG file to PDF (the same converter; also for SVGs holding a raster, e.g. snapshots).
void svg_to_pdf(const std::filesystem::path& svg, const std::filesystem::path& pdf);
// An SVG file to a PNG at `dpi` (rsvg-convert).
void svg_to_png(const std::filesystem::path& svg, const std::filesystem::path& png, double dpi);

// A length ("3.5in", "89mm", "8.9cm", "8pt", "8") in pt; throws std::invalid_argument naming
// the value and the units allowed.
double to_pt(const std::string& text);

// Parses a length for --width/--height ("3.5in", "89mm", "8.9cm", "252pt", "252") into pt;
// throws std::invalid_argument naming the value and the units allowed.
double parse_length_pt(const std::string& text);

} // namespace wap::render

namespace wap::render {
// An SVG page of width_pt holding a PNG as a raster (base64, its aspect ratio kept): the
// vorticity snapshot strip for the PDF, at the PNG's own resolution (its pixels over
// width_pt give the dpi). Throws std::runtime_error if the PNG cannot be read.
std::string raster_svg(const std::filesystem::path& png, double width_pt);
} // namespace wap::render
