#include "image/png_encoder.hpp"

#include <spng.h>

#include <cstdlib>
#include <memory>

namespace facsrig::image {

bool encodePng(const Image& image, std::vector<std::uint8_t>& png, std::string* error, const PngSettings& settings) {
  auto fail = [&](const std::string& why) {
    if (error) *error = why;
    return false;
  };
  if (image.width <= 0 || image.height <= 0 ||
      image.rgba.size() != std::size_t(image.width) * std::size_t(image.height) * 4)
    return fail("image is " + std::to_string(image.width) + "x" + std::to_string(image.height) + " with " +
                std::to_string(image.rgba.size()) + " bytes of pixels");
  std::unique_ptr<spng_ctx, decltype(&spng_ctx_free)> ctx(spng_ctx_new(SPNG_CTX_ENCODER), &spng_ctx_free);
  if (!ctx) return fail("PNG encoder: out of memory");
  spng_set_option(ctx.get(), SPNG_ENCODE_TO_BUFFER, 1);
  spng_set_option(ctx.get(), SPNG_IMG_COMPRESSION_LEVEL, settings.level);
  spng_set_option(ctx.get(), SPNG_FILTER_CHOICE, settings.filter);
  spng_ihdr ihdr{};
  ihdr.width = std::uint32_t(image.width);
  ihdr.height = std::uint32_t(image.height);
  ihdr.bit_depth = 8;
  ihdr.color_type = SPNG_COLOR_TYPE_TRUECOLOR_ALPHA;
  if (int e = spng_set_ihdr(ctx.get(), &ihdr)) return fail(std::string("PNG encoding failed: ") + spng_strerror(e));
  if (int e = spng_encode_image(ctx.get(), image.rgba.data(), image.rgba.size(), SPNG_FMT_PNG, SPNG_ENCODE_FINALIZE))
    return fail(std::string("PNG encoding failed: ") + spng_strerror(e));
  std::size_t size = 0;
  int e = 0;
  std::unique_ptr<void, decltype(&std::free)> out(spng_get_png_buffer(ctx.get(), &size, &e), &std::free);
  if (!out) return fail(std::string("PNG encoding failed: ") + spng_strerror(e));
  const auto* bytes = static_cast<const std::uint8_t*>(out.get());
  png.assign(bytes, bytes + size);
  return true;
}

}  // namespace facsrig::image
