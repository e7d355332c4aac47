// The built-in SVG rasterizer (lib/render/svg_raster): pixel values worked
// out by hand (a rectangle on whole pixels, half-covered columns, a stroke's
// rows, a circle's and a triangle's area as the sum of their coverage), and
// against rsvg-convert, the reference renderer, on hand-made documents (a
// rectangle, a circle, a rotated text, a polyline) and on the main job's
// per_grasp.svg as `eigenhand optimize` writes it: the same size, a mean
// absolute difference per channel below a stated bound, and the same colour
// at pixels well inside and well outside shapes. The same document gives the
// same bytes; what the subset does not cover is refused (the caller then
// uses rsvg-convert).
#include <gtest/gtest.h>
#include <png.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <optional>
#include <regex>
#include <string>
#include <vector>

#include "lib/render/external_tools.hpp"
#include "lib/render/png_maker.hpp"
#include "lib/render/svg_raster.hpp"
#include "tests/support/run_command.hpp"
#include "tests/support/temp_files.hpp"

using namespace eigenhand;

namespace {

struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgba;
  const unsigned char* at(int x, int y) const { return &rgba[(static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 4]; }
};

// PNG bytes decoded by libpng into 8-bit RGBA.
Image decode(const std::string& png) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  EXPECT_TRUE(png_image_begin_read_from_memory(&image, png.data(), png.size())) << image.message;
  image.format = PNG_FORMAT_RGBA;
  Image out;
  out.width = static_cast<int>(image.width);
  out.height = static_cast<int>(image.height);
  out.rgba.resize(PNG_IMAGE_SIZE(image));
  EXPECT_TRUE(png_image_finish_read(&image, nullptr, out.rgba.data(), 0, nullptr)) << image.message;
  return out;
}

std::string ours(const std::string& svg) {
  render::SvgFonts fonts;
  return render::rasterize_svg(svg, fonts);
}

std::string document(int w, int h, const std::string& body) {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(w) +
         "\" height=\"" + std::to_string(h) + "\" viewBox=\"0 0 " + std::to_string(w) + " " + std::to_string(h) +
         "\" font-family=\"DejaVu Sans Mono, Menlo, Consolas, monospace\">\n<title>t</title>\n<rect x=\"0\" y=\"0\" width=\"" +
         std::to_string(w) + "\" height=\"" + std::to_string(h) + "\" fill=\"#ffffff\"/>\n" + body + "</svg>\n";
}

// The mean over pixels and colour channels of |ours - reference|, in 1/255.
double mean_difference(const Image& a, const Image& b) {
  double sum = 0;
  for (std::size_t i = 0; i < a.rgba.size(); ++i)
    if (i % 4 != 3) sum += std::abs(static_cast<int>(a.rgba[i]) - static_cast<int>(b.rgba[i]));
  return sum / (static_cast<double>(a.rgba.size()) * 0.75);
}

void expect_colour(const Image& img, int x, int y, int r, int g, int b, const std::string& what) {
  const unsigned char* p = img.at(x, y);
  EXPECT_EQ(p[0], r) << what << " at " << x << "," << y;
  EXPECT_EQ(p[1], g) << what << " at " << x << "," << y;
  EXPECT_EQ(p[2], b) << what << " at " << x << "," << y;
  EXPECT_EQ(p[3], 255) << what << " at " << x << "," << y;
}

// The sum over the picture of 1 - red/255 on white: the area a black shape covers, in px^2.
double dark_area(const Image& img) {
  double s = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) s += 1.0 - img.at(x, y)[0] / 255.0;
  return s;
}

std::string rsvg_or_empty() { return render::find_program("rsvg-convert"); }

}  // namespace

// A 10 x 10 rectangle on whole pixels covers exactly its 100 pixels; moved by half a pixel its first and last
// columns are half covered: 255 * (1 - 0.5) = 127.5 of green and blue left, stored as 128.
TEST(SvgRaster, RectangleOnWholeAndHalfPixels) {
  const Image img = decode(ours(document(30, 20, "<rect x=\"2\" y=\"5\" width=\"10\" height=\"10\" fill=\"#ff0000\"/>\n"
                                                 "<rect x=\"15.5\" y=\"5\" width=\"10\" height=\"10\" fill=\"#0000ff\"/>\n")));
  ASSERT_EQ(img.width, 30);
  ASSERT_EQ(img.height, 20);
  int red = 0;
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < 14; ++x) {
      const bool inside = x >= 2 && x < 12 && y >= 5 && y < 15;
      if (inside) expect_colour(img, x, y, 255, 0, 0, "inside");
      else expect_colour(img, x, y, 255, 255, 255, "outside");
      red += inside;
    }
  EXPECT_EQ(red, 100);
  for (int y = 5; y < 15; ++y) {
    expect_colour(img, 15, y, 128, 128, 255, "half-covered left column");
    expect_colour(img, 25, y, 128, 128, 255, "half-covered right column");
    for (int x = 16; x < 25; ++x) expect_colour(img, x, y, 0, 0, 255, "inside");
  }
  expect_colour(img, 14, 10, 255, 255, 255, "left of it");
  expect_colour(img, 26, 10, 255, 255, 255, "right of it");
  expect_colour(img, 20, 4, 255, 255, 255, "above it");
  expect_colour(img, 20, 15, 255, 255, 255, "below it");
}

// A line of width 2 along y = 5 (butt caps) fills rows 4 and 5 from x = 2 to 12; a 1-wide line on y = 10.5
// fills row 10 exactly; a 1-wide line along y = 15 covers half of rows 14 and 15.
TEST(SvgRaster, StrokedLinesCoverTheirRows) {
  const Image img = decode(ours(document(
      16, 20,
      "<line x1=\"2\" y1=\"5\" x2=\"12\" y2=\"5\" stroke=\"black\" stroke-width=\"2\"/>\n"
      "<line x1=\"2\" y1=\"10.5\" x2=\"12\" y2=\"10.5\" stroke=\"black\" stroke-width=\"1\"/>\n"
      "<line x1=\"2\" y1=\"15\" x2=\"12\" y2=\"15\" stroke=\"black\" stroke-width=\"1\"/>\n")));
  for (int x = 2; x < 12; ++x) {
    expect_colour(img, x, 3, 255, 255, 255, "above the wide line");
    expect_colour(img, x, 4, 0, 0, 0, "the wide line");
    expect_colour(img, x, 5, 0, 0, 0, "the wide line");
    expect_colour(img, x, 6, 255, 255, 255, "below the wide line");
    expect_colour(img, x, 10, 0, 0, 0, "the line on a pixel row");
    expect_colour(img, x, 14, 128, 128, 128, "half of the line between rows");
    expect_colour(img, x, 15, 128, 128, 128, "half of the line between rows");
  }
  expect_colour(img, 1, 4, 255, 255, 255, "before the butt cap");
  expect_colour(img, 12, 4, 255, 255, 255, "after the butt cap");
}

// Coverage is exact area: a black disc of radius 6.3 at a fractional centre darkens pi r^2 = 124.69 px^2 in all
// (within the 8-bit rounding, 0.5/255 per pixel, and the polygon's 0.01 px tolerance); a triangle (0,0)
// (13.4,0) (0,9.2) shifted by (1.3, 2.7) darkens 13.4 * 9.2 / 2 = 61.64 px^2.
TEST(SvgRaster, CoverageSumsToTheShapesArea) {
  const Image disc = decode(ours(document(20, 20, "<circle cx=\"9.7\" cy=\"10.2\" r=\"6.3\" fill=\"black\"/>\n")));
  EXPECT_NEAR(dark_area(disc), M_PI * 6.3 * 6.3, 0.5 / 255 * 60 + 2 * M_PI * 6.3 * 0.01);
  const Image tri = decode(ours(document(20, 20, "<polygon points=\"1.3,2.7 14.7,2.7 1.3,11.9\" fill=\"black\"/>\n")));
  EXPECT_NEAR(dark_area(tri), 13.4 * 9.2 / 2, 0.5 / 255 * 40);
  // A ring: the disc's stroke of width 2 covers pi ((r+1)^2 - (r-1)^2) = 4 pi r.
  const Image ring = decode(ours(document(20, 20, "<circle cx=\"9.7\" cy=\"10.2\" r=\"6.3\" fill=\"none\" stroke=\"black\" stroke-width=\"2\"/>\n")));
  EXPECT_NEAR(dark_area(ring), 4 * M_PI * 6.3, 0.5 / 255 * 80 + 4 * M_PI * 7.3 * 0.01);
}

// Hand-made documents against rsvg-convert: same size, mean difference per channel below 0.25/255 (the
// rectangle), 0.5/255 (the texts: both draw unhinted DejaVu Sans Mono; the polyline) and 1/255 (the circle and
// its ring: cairo's curves are Bezier arcs); measured 0.004, 0.10, 0.12 and 0.36. And the same colour well
// inside and well outside each shape.
TEST(SvgRaster, HandMadeDocumentsMatchRsvgConvert) {
  const std::string rsvg = rsvg_or_empty();
  if (rsvg.empty()) GTEST_SKIP() << "rsvg-convert is not installed (librsvg2-bin): nothing to compare against";
  struct Case {
    std::string name, svg;
    double bound;
    std::vector<std::array<int, 5>> pixels;  // x, y, r, g, b
  };
  const std::vector<Case> cases = {
      {"rect", document(60, 40, "<rect x=\"10.3\" y=\"8.6\" width=\"30.5\" height=\"20.2\" fill=\"#1f77b4\" stroke=\"black\" stroke-width=\"0.8\"/>\n"), 0.25,
       {{25, 18, 0x1f, 0x77, 0xb4}, {2, 2, 255, 255, 255}, {50, 35, 255, 255, 255}}},
      {"circle", document(40, 40, "<circle cx=\"20.25\" cy=\"19.5\" r=\"12.5\" fill=\"#2ca02c\" stroke=\"#1f77b4\" stroke-width=\"1.5\"/>\n"), 1.0,
       {{20, 19, 0x2c, 0xa0, 0x2c}, {1, 1, 255, 255, 255}, {38, 38, 255, 255, 255}}},
      {"rotated text", document(160, 120, "<text x=\"30.00\" y=\"100.00\" transform=\"rotate(-45.0 30.00 100.00)\" font-size=\"15.0\">aa-battery Wg</text>\n"
                                          "<text x=\"80.00\" y=\"20.00\" font-size=\"12.0\" text-anchor=\"middle\" fill=\"#ff7f0e\">status (x)</text>\n"), 0.5,
       {{5, 5, 255, 255, 255}, {150, 110, 255, 255, 255}}},
      {"polyline", document(80, 60, "<polyline points=\"5,50 20,10 35,40 50,12 75,30\" fill=\"none\" stroke=\"#ff7f0e\" stroke-width=\"3\" stroke-linejoin=\"round\"/>\n"
                                      "<polygon points=\"40,45 50,55 60,45\" fill=\"#2ca02c\" fill-opacity=\"0.5\"/>\n"), 0.5,
       {{20, 11, 0xff, 0x7f, 0x0e}, {2, 2, 255, 255, 255}, {70, 55, 255, 255, 255}}},
  };
  for (const Case& c : cases) {
    const Image a = decode(ours(c.svg)), b = decode(render::svg_to_png(rsvg, c.svg));
    ASSERT_EQ(a.width, b.width) << c.name;
    ASSERT_EQ(a.height, b.height) << c.name;
    const double mad = mean_difference(a, b);
    EXPECT_LT(mad, c.bound) << c.name;
    EXPECT_GT(mad, 0.0) << c.name << ": the two renderers cannot agree to the last bit everywhere";
    for (const auto& p : c.pixels) {
      expect_colour(a, p[0], p[1], p[2], p[3], p[4], c.name + " (ours)");
      expect_colour(b, p[0], p[1], p[2], p[3], p[4], c.name + " (rsvg-convert)");
    }
  }
}

// The main job's picture as `eigenhand optimize` writes it: its PNG is our rasterizer's, byte for byte, and
// within 0.3/255 per channel (measured 0.10) of rsvg-convert's of the same per_grasp.svg; every status cell's middle pixel has
// its status's colour in both, and the margin is white.
TEST(SvgRaster, TheMainJobsPlotMatchesRsvgConvert) {
  test::TempDir dir;
  const auto r = test::run("optimize -q -o " + dir.file("opt"));
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string svg = test::read_text(dir.file("opt/per_grasp.svg"));
  const std::string png = test::read_text(dir.file("opt/per_grasp.png"));
  EXPECT_EQ(png, ours(svg));
  const std::string rsvg = rsvg_or_empty();
  if (rsvg.empty()) GTEST_SKIP() << "rsvg-convert is not installed (librsvg2-bin): nothing to compare against";
  const Image a = decode(png), b = decode(render::svg_to_png(rsvg, svg));
  ASSERT_EQ(a.width, 1200);
  ASSERT_EQ(a.height, 700);
  ASSERT_EQ(b.width, a.width);
  ASSERT_EQ(b.height, a.height);
  EXPECT_LT(mean_difference(a, b), 0.3);
  const std::size_t strip = svg.find("<g id=\"status-baseline\">");
  ASSERT_NE(strip, std::string::npos);
  const std::regex cell("<rect x=\"([0-9.]+)\" y=\"([0-9.]+)\" width=\"([0-9.]+)\" height=\"([0-9.]+)\" fill=\"#([0-9a-f]{6})\"");
  int cells = 0;
  for (auto it = std::sregex_iterator(svg.begin() + static_cast<long>(strip), svg.end(), cell); it != std::sregex_iterator() && cells < 400; ++it) {
    const auto& m = *it;
    const double x = std::stod(m[1]), y = std::stod(m[2]), w = std::stod(m[3]), h = std::stod(m[4]);
    if (w < 3 || h < 3) continue;  // only cells wide enough to have a pixel clear of their white outline
    const unsigned colour = static_cast<unsigned>(std::stoul(m[5].str(), nullptr, 16));
    const int px = static_cast<int>(std::floor(x + w / 2)), py = static_cast<int>(std::floor(y + h / 2));
    expect_colour(a, px, py, colour >> 16, (colour >> 8) & 0xFF, colour & 0xFF, "status cell (ours)");
    expect_colour(b, px, py, colour >> 16, (colour >> 8) & 0xFF, colour & 0xFF, "status cell (rsvg-convert)");
    ++cells;
  }
  EXPECT_GE(cells, 100);
  expect_colour(a, 3, 3, 255, 255, 255, "margin (ours)");
  expect_colour(b, 3, 3, 255, 255, 255, "margin (rsvg-convert)");
  expect_colour(a, 1190, 300, 255, 255, 255, "margin (ours)");
}

// The same bytes again, and with any thread count (the picture is cut into bands of 128 rows whatever the
// threads; a 300-row one has three).
TEST(SvgRaster, TheSameDocumentGivesTheSameBytes) {
  const std::string svg = document(50, 300, "<circle cx=\"20.3\" cy=\"128.1\" r=\"17.7\" fill=\"#1f77b4\"/>\n<text x=\"5\" y=\"260\" font-size=\"9\">grasp 7</text>\n");
  render::SvgFonts fonts;
  const std::string a = render::rasterize_svg(svg, fonts, 1), b = render::rasterize_svg(svg, fonts, 1);
  EXPECT_EQ(a, b);
  EXPECT_EQ(a, render::rasterize_svg(svg, fonts, 2));
  EXPECT_EQ(a, render::rasterize_svg(svg, fonts, 5));
  EXPECT_EQ(a.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
}

// Across the bands' borders (rows 128 and 256) nothing shows: a rectangle from y = 100.5 to 280.5 fills rows
// 101 to 279 and half of rows 100 and 280; a disc on the border darkens its area, pi r^2.
TEST(SvgRaster, BandsJoinWithoutASeam) {
  const Image img = decode(ours(document(60, 300, "<rect x=\"4\" y=\"100.5\" width=\"10\" height=\"180\" fill=\"black\"/>\n")));
  for (int y = 95; y < 286; ++y) {
    const int expected = y < 100 || y > 280 ? 255 : y == 100 || y == 280 ? 128 : 0;
    expect_colour(img, 8, y, expected, expected, expected, "the rectangle across the bands");
  }
  const Image disc = decode(ours(document(40, 300, "<circle cx=\"20\" cy=\"128.3\" r=\"11.5\" fill=\"black\"/>\n")));
  EXPECT_NEAR(dark_area(disc), M_PI * 11.5 * 11.5, 0.5 / 255 * 80 + 2 * M_PI * 11.5 * 0.01);
}

// Outside the subset: refused with what was met, so that the caller hands the document to rsvg-convert.
TEST(SvgRaster, WhatTheSubsetDoesNotCoverIsRefused) {
  render::SvgFonts fonts;
  const auto refused = [&](const std::string& body, const std::string& needle) {
    try {
      render::rasterize_svg(document(20, 20, body), fonts);
      ADD_FAILURE() << "drawn: " << body;
    } catch (const render::SvgNotCovered& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
      EXPECT_FALSE(e.font_missing());
    }
  };
  refused("<clipPath id=\"c\"><rect x=\"0\" y=\"0\" width=\"5\" height=\"5\"/></clipPath>\n", "<clipPath>");
  refused("<path d=\"M 0 0 L 5 5\"/>\n", "<path>");
  refused("<rect x=\"1\" y=\"1\" width=\"5\" height=\"5\" rx=\"2\"/>\n", "rx");
  refused("<rect x=\"1\" y=\"1\" width=\"5\" height=\"5\" fill=\"url(#g)\"/>\n", "colour");
  refused("<text x=\"1\" y=\"10\" font-size=\"9\">\xe6\xbc\xa2</text>\n", "lacks");  // a character DejaVu Sans Mono has none of
  refused("<g opacity=\"0.5\"><rect x=\"1\" y=\"1\" width=\"5\" height=\"5\"/></g>\n", "opacity");
}

// Without the font, a document with text is refused as font_missing (one without is still drawn), and PngMaker
// falls back to rsvg-convert and says why once.
TEST(SvgRaster, AMissingFontFallsBackToRsvgConvert) {
  test::TempDir empty;
  render::SvgFonts fonts(empty.path().string());
  const std::string with_text = document(40, 20, "<text x=\"2\" y=\"12\" font-size=\"10\">abc</text>\n");
  try {
    render::rasterize_svg(with_text, fonts);
    ADD_FAILURE() << "drawn without a font";
  } catch (const render::SvgNotCovered& e) {
    EXPECT_TRUE(e.font_missing());
    EXPECT_NE(std::string(e.what()).find("DejaVuSansMono.ttf"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(render::rasterize_svg(document(40, 20, "<rect x=\"2\" y=\"2\" width=\"5\" height=\"5\"/>\n"), fonts));
  render::PngMaker maker(1, empty.path().string());
  const std::optional<std::string> png = maker.png(with_text);
  const std::string note = maker.take_note();
  EXPECT_NE(note.find("not installed"), std::string::npos) << note;
  EXPECT_NE(note.find("rsvg-convert"), std::string::npos) << note;
  EXPECT_EQ(maker.take_note(), "");
  if (rsvg_or_empty().empty()) {
    EXPECT_FALSE(png.has_value());
  } else {
    ASSERT_TRUE(png.has_value());
    const Image img = decode(*png);
    EXPECT_EQ(img.width, 40);
    EXPECT_EQ(img.height, 20);
  }
}

// Coordinates far outside the picture are clipped (a huge disc covers it all, a rectangle wholly left of it
// covers nothing), numbers that are not finite are refused, and a picture larger than the rasterizer draws is
// left to rsvg-convert.
TEST(SvgRaster, FarAndNonFiniteCoordinates) {
  const Image huge = decode(ours(document(8, 8, "<circle cx=\"1e200\" cy=\"4\" r=\"2e200\" fill=\"black\"/>\n"
                                              "<rect x=\"-1e300\" y=\"0\" width=\"1e290\" height=\"8\" fill=\"#ff0000\"/>\n")));
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) expect_colour(huge, x, y, 0, 0, 0, "inside the huge disc");
  const Image across = decode(ours(document(8, 8, "<line x1=\"-1e9\" y1=\"4\" x2=\"1e9\" y2=\"4\" stroke=\"black\" stroke-width=\"2\"/>\n")));
  for (int x = 0; x < 8; ++x) expect_colour(across, x, 3, 0, 0, 0, "the long line"), expect_colour(across, x, 5, 255, 255, 255, "under it");
  render::SvgFonts fonts;
  EXPECT_THROW(render::rasterize_svg(document(8, 8, "<circle cx=\"nan\" cy=\"4\" r=\"2\"/>\n"), fonts), render::SvgNotCovered);
  EXPECT_THROW(render::rasterize_svg(document(8, 8, "<polygon points=\"0,0 inf,4 2,2\"/>\n"), fonts), render::SvgNotCovered);
  EXPECT_THROW(render::rasterize_svg(document(9000, 8, ""), fonts), render::SvgNotCovered);
}
