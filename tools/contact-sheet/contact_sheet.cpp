// contact-sheet: tiles rendered PNGs into a labelled grid with facsrig's own image code.
//   contact-sheet <out.png> <columns> <title> <label>=<tile.png> ...
// A label "AU12" is written with its FACS name from the catalog ("AU12 Lip Corner Puller");
// any other label is written as given. Tiles must all have the size of the first one.
#include <algorithm>
#include <charconv>
#include <cstdio>
#include <string>
#include <vector>

#include "core/au_catalog.hpp"
#include "image/image.hpp"
#include "image/png_encoder.hpp"

namespace {

using facsrig::image::Image;
using facsrig::image::Rgba8;

// "AU12" -> "AU12 Lip Corner Puller"; other labels unchanged.
std::string caption(const std::string& label) {
  if (label.size() > 2 && label.compare(0, 2, "AU") == 0) {
    int code = 0;
    auto [p, ec] = std::from_chars(label.data() + 2, label.data() + label.size(), code);
    if (ec == std::errc() && p == label.data() + label.size())
      if (const facsrig::core::AuInfo* au = facsrig::core::findAu(code)) return label + " " + std::string(au->name);
  }
  return label;
}

int fail(const std::string& msg) {
  std::fprintf(stderr, "contact-sheet: error: %s\n", msg.c_str());
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 5) {
    std::fprintf(stderr, "usage: contact-sheet <out.png> <columns> <title> <label>=<tile.png> ...\n");
    return 2;
  }
  const std::string out = argv[1], title = argv[3];
  int cols = 0;
  {
    const std::string c = argv[2];
    auto [p, ec] = std::from_chars(c.data(), c.data() + c.size(), cols);
    if (ec != std::errc() || p != c.data() + c.size() || cols < 1 || cols > 64)
      return fail("columns: '" + c + "' is not a number from 1 to 64");
  }
  struct Tile { std::string caption; Image image; };
  std::vector<Tile> tiles;
  for (int i = 4; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto eq = arg.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == arg.size())
      return fail("argument " + std::to_string(i) + " '" + arg + "': expected <label>=<tile.png>");
    std::string err;
    auto img = facsrig::image::readPng(arg.substr(eq + 1), &err);
    if (!img) return fail(err);
    if (!tiles.empty() && (img->width != tiles[0].image.width || img->height != tiles[0].image.height))
      return fail(arg.substr(eq + 1) + ": " + std::to_string(img->width) + "x" + std::to_string(img->height) +
                  " differs from the first tile's " + std::to_string(tiles[0].image.width) + "x" +
                  std::to_string(tiles[0].image.height));
    tiles.push_back({caption(arg.substr(0, eq)), std::move(*img)});
  }
  const int tw = tiles[0].image.width, th = tiles[0].image.height;
  const int band = facsrig::image::kGlyphHeight + 6, titleH = 2 * facsrig::image::kGlyphHeight + 8, gap = 4;
  const int rows = (static_cast<int>(tiles.size()) + cols - 1) / cols;
  const int ncols = std::min<int>(cols, static_cast<int>(tiles.size()));
  Image sheet;
  sheet.width = gap + ncols * (tw + gap);
  sheet.height = titleH + rows * (th + band + gap);
  sheet.rgba.assign(static_cast<std::size_t>(sheet.width) * sheet.height * 4, 0);
  facsrig::image::fillRect(sheet, 0, 0, sheet.width, sheet.height, Rgba8{32, 32, 36, 255});
  const Rgba8 white{235, 235, 235, 255};
  facsrig::image::drawText(sheet.rgba.data(), sheet.width, sheet.height, gap, 4, title, white, 2);
  for (std::size_t i = 0; i < tiles.size(); ++i) {
    const int x0 = gap + static_cast<int>(i % cols) * (tw + gap);
    const int y0 = titleH + static_cast<int>(i / cols) * (th + band + gap);
    const Image& t = tiles[i].image;
    for (int y = 0; y < th; ++y)
      std::copy_n(&t.rgba[static_cast<std::size_t>(y) * tw * 4], tw * 4,
                  &sheet.rgba[(static_cast<std::size_t>(y0 + y) * sheet.width + x0) * 4]);
    std::string cap = tiles[i].caption;
    const std::size_t maxChars = static_cast<std::size_t>(tw / facsrig::image::kGlyphWidth);
    if (cap.size() > maxChars) cap.resize(maxChars);  // never spill into the next tile
    facsrig::image::drawText(sheet.rgba.data(), sheet.width, sheet.height, x0 + 1, y0 + th + 3, cap, white);
  }
  // The sheets live in the repository: compressed hard (libdeflate 12, the
  // Average filter; about 0.55x the bytes of the renderer's fast setting).
  std::string err;
  if (!facsrig::image::writePng(sheet, out, &err, {12, facsrig::image::PngFilter::Average})) return fail(err);
  std::printf("contact-sheet: wrote %s (%dx%d, %zu tiles)\n", out.c_str(), sheet.width, sheet.height, tiles.size());
  return 0;
}
