#include "app/window_overlay.hpp"

#include <algorithm>
#include <cstdio>

namespace facsrig::app {

image::Image drawOverlay(const core::FaceState& state, const OverlayInfo& info, int scale) {
  scale = std::max(scale, 1);
  std::vector<std::string> header;
  char line[128];
  std::snprintf(line, sizeof line, "facsrig  %.1f fps  tick %llu", info.fps, static_cast<unsigned long long>(state.tick));
  header.emplace_back(line);
  if (info.renderScale < 1.0f) {
    std::snprintf(line, sizeof line, "  drawn at %.0f %% across and down", double(info.renderScale) * 100.0);
    header.back() += line;
  }
  for (const auto& [k, v] : info.status) header.push_back(k + ": " + v);
  std::string idle = "idle:";
  for (std::size_t b = 0; b < core::kIdleBehaviourCount; ++b)
    idle += " " + std::string(idleBehaviourName(core::IdleBehaviour(b))) + (state.idleEnabled[b] ? " on" : " off");
  header.push_back(idle);
  header.emplace_back("keys: 1 idle off  2 idle on  3 blink  4 neck  5 mouth  6 eyelids  F11  Esc  H");

  std::vector<core::ChannelId> active;
  for (core::ChannelId c = 0; c < state.output.size(); ++c)
    if (state.output[c] > 0.01 || (c < state.target.size() && state.target[c] > 0.01)) active.push_back(c);

  const int lineH = (image::kGlyphHeight + 3) * scale, pad = 6 * scale;
  const int labelW = image::textWidth("AU12L ", scale), barW = 120 * scale, valueW = image::textWidth(" 5.00", scale);
  int width = labelW + barW + valueW;
  for (const auto& h : header) width = std::max(width, image::textWidth(h, scale));
  width += 2 * pad;
  const int height = 2 * pad + lineH * int(header.size() + (active.empty() ? 1 : active.size())) + lineH / 2;

  image::Image img;
  img.width = width;
  img.height = height;
  img.rgba.assign(std::size_t(width) * std::size_t(height) * 4, 0);
  fillRect(img, 0, 0, width, height, {12, 14, 18, 170});
  const image::Rgba8 text{235, 238, 242, 255}, dim{170, 176, 186, 255};
  int y = pad;
  for (std::size_t i = 0; i < header.size(); ++i, y += lineH)
    drawText(img.rgba.data(), width, height, pad, y, header[i], i == 0 ? text : dim, scale);
  y += lineH / 2;
  if (active.empty()) drawText(img.rgba.data(), width, height, pad, y, "no active AUs", dim, scale);
  for (core::ChannelId c : active) {
    const double out = std::clamp(state.output[c], 0.0, 5.0);
    const double target = c < state.target.size() ? std::clamp(state.target[c], 0.0, 5.0) : 0.0;
    drawText(img.rgba.data(), width, height, pad, y, core::channel(c).name, text, scale);
    const int bx = pad + labelW, bh = image::kGlyphHeight * scale - scale;
    fillRect(img, bx, y, barW, bh, {60, 64, 72, 220});
    fillRect(img, bx, y, int(barW * out / 5.0), bh, {110, 180, 240, 255});
    fillRect(img, bx + int(barW * target / 5.0) - scale, y - scale, 2 * scale, bh + 2 * scale, {250, 210, 90, 255});
    std::snprintf(line, sizeof line, " %.2f", out);
    drawText(img.rgba.data(), width, height, bx + barW, y, line, dim, scale);
    y += lineH;
  }
  return img;
}

}  // namespace facsrig::app
