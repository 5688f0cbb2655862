// The triangles of a draw that can face the camera. llvmpipe shades every
// vertex a draw names and sets up every triangle before it culls the back
// faces itself, so for a head seen from one side a third of its vertex work
// goes to triangles that show nothing. Dropping those first changes no
// pixel: a triangle goes only when its window-space area is negative by more
// than snapping its corners to llvmpipe's 1/256-pixel grid could change (the
// margin allows 1/64 pixel per pixel of edge, 4x the most snapping moves it;
// the rest is for the projection's own error, below), and a triangle with a
// corner behind the camera, outside the view or within 1/1024 of its planes
// stays, for the GPU to clip and cull as it would.
//
// With one sample per pixel, at its centre, a front face whose bounding box
// holds no pixel centre across or down makes no fragment, yet llvmpipe sets
// it up, bins it and tests a 4x4 block for it (its box test rounds out to
// whole pixels). On the bundled head at 512x512 that is one front face in
// 15, mostly slivers; they go too when the caller says where the centres
// are: a centre within 1/64 pixel of a triangle's box counts as in it, so
// again no pixel changes.
//
// Both margins assume that the window positions here and llvmpipe's differ
// by well under 1/128 pixel. They differ by rounding (projectionErrorPixels),
// which grows with the world coordinates and the pixels per unit; beyond
// kTrustedProjectionError the caller leaves every triangle to llvmpipe.
#pragma once

#include <cstddef>
#include <cstdint>

#include <glm/glm.hpp>

namespace facsrig::render {

// Window-space x, y (pixels, from the viewport's centre) of positions[0,
// count) under `clipFromModel`; NaN for a position behind the camera, beyond
// or near the view's planes (where llvmpipe would clip), so that no triangle
// using it is dropped.
void projectForCulling(const glm::vec3* positions, std::size_t count, const glm::mat4& clipFromModel,
                       glm::vec2 halfViewport, glm::vec2* window);

// At most how far projectForCulling's window positions stray from
// llvmpipe's, in pixels. The vertex shader multiplies by the model matrix,
// then by the view-projection, rounding to floats after each, where
// projectForCulling multiplies by their product: the two differ by a few
// units in the last place of the largest coordinate involved (`reach`: the
// farthest world position from the origin plus the camera's distance from
// it), which `projection` turns into pixels at the nearest depth drawn
// (`nearestDepth`; never nearer than its near plane). Infinite when the
// projection is neither a perspective nor an orthographic one.
float projectionErrorPixels(const glm::mat4& projection, glm::vec2 halfViewport, float reach, float nearestDepth);
// Up to this the margins hold beside snapping (the back faces' needs the
// most: it allows 1/128 pixel in all, of which snapping takes 1/512).
inline constexpr float kTrustedProjectionError = 1.0f / 256.0f;

// Where the pixel centres of a single-sampled viewport lie among the window
// positions above: adding `shift` puts them on whole numbers.
struct PixelCentres {
  glm::vec2 shift;
};
// For a viewport of `halfViewport` times two pixels, sampled once per pixel.
PixelCentres pixelCentresOf(glm::vec2 halfViewport);

// Copies to `out` (in order) the triangles of indices[0, count) that are not
// surely back faces, by the window positions above, and with `centres` also
// not surely between the pixel centres; returns how many indices it wrote.
// `clockwiseFront`: the front faces wind clockwise on screen (a mirroring
// transform). A trailing partial triangle is kept. Indices must be below the
// number of window positions.
std::size_t keepFacing(const glm::vec2* window, const std::uint32_t* indices, std::size_t count, bool clockwiseFront,
                       const PixelCentres* centres, std::uint32_t* out);

}  // namespace facsrig::render
