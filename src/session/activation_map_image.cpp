#include "session/activation_map_image.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace facsrig::session {

namespace {

constexpr int kScale = 2;                    // text scale
constexpr int kRowHeight = 18;               // one AU row
constexpr int kPlotWidth = 640;              // time axis of one panel
constexpr int kMargin = 12;
constexpr image::Rgba8 kBackground{24, 24, 28, 255};
constexpr image::Rgba8 kText{230, 230, 230, 255};
constexpr image::Rgba8 kAxis{120, 120, 130, 255};

int labelWidth() { return image::textWidth("AU45", kScale) + 8; }

void text(image::Image& img, int x, int y, const std::string& s, image::Rgba8 c) {
  drawText(img.rgba.data(), img.width, img.height, x, y, s, c, kScale);
}

std::string seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, s < 10.0 && s != std::floor(s) ? "%.1f" : "%.0f", s);
  return buf;
}

// A tick spacing of 1, 2 or 5 x 10^n seconds giving at most ~8 labels.
double tickStep(double duration) {
  const double raw = duration / 8.0;
  const double p = std::pow(10.0, std::floor(std::log10(std::max(raw, 1e-6))));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= raw) return m * p;
  return 10.0 * p;
}

void drawPanel(image::Image& img, int x0, int y0, const HeatmapPanel& p) {
  const ActivationMap& m = *p.map;
  text(img, x0, y0, p.title, kText);
  const int top = y0 + image::kGlyphHeight * kScale + 8;
  const int plotX = x0 + labelWidth();
  for (std::size_t r = 0; r < m.aus.size(); ++r) {
    const int y = top + int(r) * kRowHeight;
    text(img, x0, y + (kRowHeight - image::kGlyphHeight * kScale) / 2 + 1, "AU" + std::to_string(m.aus[r]), kText);
    for (int x = 0; x < kPlotWidth && m.columns; ++x) {
      const std::size_t col = std::min(m.columns - 1, std::size_t(double(x) * double(m.columns) / kPlotWidth));
      fillRect(img, plotX + x, y, 1, kRowHeight - 2, heatColor(m.at(r, col)));
    }
  }
  // Time axis.
  const int axisY = top + int(m.aus.size()) * kRowHeight + 2;
  fillRect(img, plotX, axisY, kPlotWidth, 1, kAxis);
  const double step = tickStep(m.duration);
  for (double t = 0.0; m.duration > 0.0 && t <= m.duration + 1e-9; t += step) {
    const int x = plotX + int(std::lround(t / m.duration * (kPlotWidth - 1)));
    fillRect(img, x, axisY, 1, 6, kAxis);
    const std::string label = seconds(t);
    text(img, std::min(x - image::textWidth(label, kScale) / 2, plotX + kPlotWidth - image::textWidth(label, kScale)), axisY + 8,
         label, kText);
  }
  const std::string unit = "time (s)";
  text(img, plotX + kPlotWidth - image::textWidth(unit, kScale), axisY + 10 + image::kGlyphHeight * kScale, unit, kAxis);
}

int panelHeight(const ActivationMap& m) {
  return image::kGlyphHeight * kScale + 8 + int(m.aus.size()) * kRowHeight + 2 + 10 + 2 * image::kGlyphHeight * kScale + 4;
}

}  // namespace

image::Rgba8 heatColor(double v) {
  const double x = std::clamp(v / 5.0, 0.0, 1.0) * 3.0;  // black -> red -> yellow -> white
  auto c = [](double f) { return std::uint8_t(std::lround(std::clamp(f, 0.0, 1.0) * 255.0)); };
  return image::Rgba8{c(x), c(x - 1.0), c(x - 2.0), 255};
}

image::Image drawHeatmaps(const std::vector<HeatmapPanel>& panels, const std::string& caption) {
  const int panelWidth = labelWidth() + kPlotWidth;
  int height = 0;
  for (const auto& p : panels) height = std::max(height, panelHeight(*p.map));
  const int legendHeight = 2 * image::kGlyphHeight * kScale + 16;
  const int captionHeight = caption.empty() ? 0 : image::kGlyphHeight * kScale + 8;
  image::Image img;
  img.width = kMargin + int(panels.size()) * (panelWidth + kMargin) + (panels.empty() ? panelWidth : 0);
  img.height = kMargin + height + legendHeight + captionHeight + kMargin;
  img.rgba.resize(std::size_t(img.width) * std::size_t(img.height) * 4);
  fillRect(img, 0, 0, img.width, img.height, kBackground);
  for (std::size_t i = 0; i < panels.size(); ++i) drawPanel(img, kMargin + int(i) * (panelWidth + kMargin), kMargin, panels[i]);

  // Colour scale 0-5 with the FACS letters, so a reader can read intensities off the map.
  int y = kMargin + height + 4;
  const int x0 = kMargin + labelWidth();
  const int w = 300;
  for (int x = 0; x < w; ++x) fillRect(img, x0 + x, y, 1, 10, heatColor(5.0 * x / (w - 1)));
  for (int level = 0; level <= 5; ++level) {
    const std::string label = level == 0 ? "0" : std::to_string(level) + std::string(1, char('A' + level - 1));
    const int x = x0 + level * (w - 1) / 5;
    text(img, std::min(x - image::textWidth(label, kScale) / 2 + 1, x0 + w - image::textWidth(label, kScale) + 12), y + 14, label, kText);
  }
  text(img, x0 + w + 24, y, "intensity", kAxis);
  if (!caption.empty()) text(img, kMargin, y + legendHeight, caption, kText);
  return img;
}

}  // namespace facsrig::session
