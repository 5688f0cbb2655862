// The OpenGL 3.3 core renderer: one code path for the window and offscreen.
// Owns the model's GPU buffers and textures, blends morphs on the CPU,
// poses nodes, shades (skin, eyes, cornea, mouth interior, hair), draws a
// neutral backdrop and antialiases (FXAA post filter or 4x MSAA resolve).
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "render/colour_depth_target.hpp"
#include "render/camera.hpp"
#include "render/gl_api.hpp"
#include "image/fxaa.hpp"
#include "render/helper_thread.hpp"
#include "model/model.hpp"
#include "render/morph_blender.hpp"
#include "render/pose_binding.hpp"
#include "render/shading.hpp"
#include "render/skinner.hpp"
#include "render/stage_timer.hpp"
#include "render/surface_programs.hpp"
#include "render/wrinkle_amounts.hpp"

namespace facsrig::render {

enum class Antialiasing { None, Fxaa, Msaa4 };
std::optional<Antialiasing> antialiasingByName(std::string_view name);  // none, fxaa, msaa
std::string_view antialiasingName(Antialiasing a);

struct FrameStats {
  double blendMs = 0.0;   // CPU morph blending (and skinning) of the last setPose
  double uploadMs = 0.0;  // buffer uploads of the last setPose
  int uploadedVertices = 0;  // whose positions and normals it uploaded
  double cullMs = 0.0;    // dropping triangles on the CPU before the last draw (facing_cull.hpp)
  int culledTriangles = 0;  // how many it dropped
  double aheadMs = 0.0;   // blending (and culling) done ahead on the helper before this setPose (0: none blended;
                          // wasted when the pose was not the one announced)
  int skinFlushes = 0;    // draws since the last setPose whose skin went to the rasterisers before the rest (setSkinFlush)
};

class Renderer {
 public:
  // Uploads `model` (which must outlive the renderer) with the current context.
  static std::variant<std::unique_ptr<Renderer>, std::string> create(const GlApi& gl, const model::Model& model);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // The model's rest positions/normals changed (a new identity): re-upload
  // them and restart blending from them. Costs one upload, not per frame.
  void restChanged();

  // Morph weights and node transforms for the next draws.
  void setPose(const ModelPose& pose);
  // The pose the setPose after this one will get, when the caller knows it
  // (a sequence rendered offline): its morph blending starts on the helper
  // thread now and runs while this frame is drawn, when one core is idle
  // (llvmpipe's rasterisers wait for the draw calls). setPose then only
  // uploads it. A different pose there is blended as usual. Streams with a
  // skin are left to setPose (their joints belong to that pose). The job
  // reads the model: change it only after the next setPose or finishAhead().
  // `camera` and the frame size are the next frame's, for its culling.
  void blendAhead(const ModelPose& next, const Camera& camera, int width, int height);
  void finishAhead();  // waits for blendAhead's job, if one is out
  // Back faces of the large one-sided parts are dropped on the CPU before
  // each draw (facing_cull.hpp: the image is the same); off draws them all
  // for llvmpipe to cull, as before (bench --no-cpu-cull compares).
  void setCpuCulling(bool on) {
    finishAhead();  // the job reads the switch
    cpuCulling_ = on;
  }
  // The skin's scene goes to llvmpipe's rasterisers before the rest of the
  // frame is drawn (drawScene); off keeps the frame one scene, as before
  // (bench --no-skin-flush compares). The image is the same either way.
  void setSkinFlush(bool on) { skinFlush_ = on; }
  // MSAA frames copy the backdrop into and resolve only the rectangle that
  // holds the character (screenRect), and the resolved backdrop around it; off
  // resolves the whole frame, as before (bench --msaa-whole-frame compares).
  // The image is the same either way.
  void setMsaaCharacterRect(bool on) { msaaRect_ = on; }
  // draw()'s FXAA: in memory (filterInPlace, the default) or by the GL
  // pass, which the tests hold the in-memory filter to.
  void setGpuFxaa(bool on) { gpuFxaa_ = on; }
  const FrameStats& stats() const { return stats_; }
  // Per-stage timing (bench --stages); null turns it off. Not owned.
  void setStageTimer(StageTimer* timer) { timer_ = timer ? timer : &noTimer_; }

  // Draws the frame into framebuffer `target` (0: the window's) of w x h
  // pixels. False with a message when a framebuffer cannot be made.
  bool draw(const Camera& camera, int width, int height, unsigned target, Antialiasing aa, std::string* error);
  // draw() shades this fraction of the target's pixels across and down and
  // scales the frame up into it (the live window's --render-scale): on
  // llvmpipe a frame's cost follows its pixels. 1, the default, draws every
  // pixel; values are clamped to [kMinRenderScale, 1]. drawImage ignores it.
  void setRenderScale(float scale);
  float renderScale() const { return renderScale_; }
  static constexpr float kMinRenderScale = 0.25f;
  // Waits until every draw so far is done (glFinish): the live window's
  // dynamic resolution times a frame's work so, without its vsync wait.
  void finish();

  // Composites an RGBA image (top row first, straight alpha) at pixel (x, y)
  // from the top-left of `target`.
  void drawOverlay(const std::uint8_t* rgba, int w, int h, int x, int y, int targetWidth, int targetHeight,
                   unsigned target);

  // Reads `target` back as RGBA, top row first.
  void readPixels(unsigned target, int width, int height, std::vector<std::uint8_t>& rgba);

  // draw() and readPixels() into `out`, for frames read back anyway: FXAA
  // then filters the image in memory, split with the helper thread, instead
  // of in a second llvmpipe pass (image/fxaa.hpp says why).
  // `next`, when given, is blended ahead (blendAhead) while this frame is drawn.
  bool drawImage(const Camera& camera, int width, int height, unsigned target, Antialiasing aa, image::Image& out,
                 std::string* error, const ModelPose* next = nullptr);

  const model::Model& model() const { return model_; }

 private:
  // A primitive's triangles that can face the camera: its plain ones first
  // (wrinkleFirst of them), then those a wrinkle mask touches.
  struct Culled {
    std::vector<std::uint32_t> indices;
    int wrinkleFirst = 0;
    bool valid = false;
  };
  struct GpuStream {
    unsigned positions = 0, normals = 0, uvs = 0;
    unsigned tangents = 0;  // 0 when the stream has none
    unsigned wrinkles = 0;  // per-vertex wrinkle amounts; 0 when the mesh has no wrinkle map
    std::unique_ptr<MorphBlender> blender;
    std::unique_ptr<WrinkleAmounts> amounts;  // null without a wrinkle map
    std::unique_ptr<Skinner> skinner;         // null unless the nodes show the stream with a skin
    int skin = -1;                            // that skin (the loader saw to it that there is one)
    bool skinned = false;                     // skinned since the skinner was made
    model::Bounds bounds;                     // of the blended positions, model space (world when skinned)
    std::size_t mesh = 0;
    bool aheadBlended = false;                // blendAhead changed the blender's arrays since the last upload
    bool aheadCulled = false;                 // and culled its primitives for them (GpuPrimitive::ahead)
    std::uint64_t moves = 0;                  // counts the poses that moved its vertices (culling redone)
    std::vector<glm::vec2> window;            // its vertices in window space, for culling (facing_cull.hpp)
  };
  struct GpuPrimitive {
    unsigned vao = 0, indices = 0;
    int count = 0;
    std::size_t mesh = 0, stream = 0;
    int material = -1;
    Shading shading = Shading::Generic;
    float occlusion = 1.0f;
    bool mouth = false;
    glm::vec2 depth{0};       // model space: the front-most and back-most z
    glm::vec2 mouthDepth{0};  // the same over every mouth part of the mesh (mouth parts only)
    bool wrinkled = false;  // skin with a vertex under a wrinkle mask
    int wrinkleFirst = 0;   // the first index of the triangles a mask touches (they come last); count if none
    glm::vec3 center{0};  // model space, for sorting blended parts
    int mainJoint = -1;   // skinned streams: the joint weighing most on this part (places its centre and mouth depth)
    // Back faces dropped on the CPU (cullBackFaces): the whole index list as
    // uploaded at start (empty when the primitive is never culled), what the
    // index buffer holds now, and what it was culled for.
    std::vector<std::uint32_t> allIndices;
    int drawnCount = 0, drawnWrinkleFirst = 0;
    glm::mat4 culledFor{0.0f};
    glm::vec2 culledSize{0.0f};  // the half viewport: the margin is in pixels
    bool culledCentres = false;  // also dropped what fell between the pixel centres
    std::uint64_t culledMoves = ~std::uint64_t(0);
    // Culled by blendAhead's job for the positions it blended, for clip
    // matrix aheadFor at half viewport aheadSize (and the centres or not).
    Culled ahead;
    glm::mat4 aheadFor{0.0f};
    glm::vec2 aheadSize{0.0f};
    bool aheadCentres = false;
  };
  // One primitive to cull (cullPrimitives).
  struct CullTask {
    GpuPrimitive* p;
    glm::mat4 clip;
    bool clockwiseFront;
    Culled* out;
    std::array<std::size_t, 5> cuts{};  // runs of its index list: plain in two, wrinkled in two
    std::array<std::size_t, 4> kept{};
  };
  // Draw passes in order (see drawOrder).
  enum Pass { kSkinPass, kOpaquePass, kMaskedPass, kBlendedPass };
  struct DrawItem {
    int pass;
    float depth;            // blended parts: farther first
    std::size_t primitive;
  };
  struct Targets {
    int width = 0, height = 0;
    unsigned sceneFbo = 0, sceneColor = 0, sceneDepth = 0;  // FXAA input
    ColourDepthTarget msaa;
    // The backdrop drawn once at this size, copied per frame (single- and multisampled).
    unsigned backdropFbo = 0, backdropColor = 0, msaaBackdropFbo = 0, msaaBackdropColor = 0;
    // The multisampled backdrop resolved once: what an MSAA frame shows where nothing is drawn.
    unsigned resolvedBackdropFbo = 0, resolvedBackdropColor = 0;
    // The window's frames are drawn here and copied to it once (windowFrame).
    ColourDepthTarget frame;
    bool frameFailed = false;  // it could not be made at this size: draw into the window
  };

  Renderer(const GlApi& gl, const model::Model& model) : gl_(gl), model_(model), surfaces_(gl) {}
  bool init(std::string* error);
  // Start-up stages: programs, textures, then meshes (vertex streams and primitives).
  bool createPrograms(std::string* error);
  bool prepareSurfaces(std::string* error);
  static SurfaceVariant variantOf(const GpuPrimitive& p, const model::Material* m, bool masked, bool wrinkleMap);
  // The pass a primitive draws in: it decides the masked variant (prepared and drawn alike).
  static bool blendedOf(const GpuPrimitive& p, const model::Material* m);
  static bool maskedPassOf(const GpuPrimitive& p, const model::Material* m);
  unsigned compile(const char* vs, const char* fs, const char* name, std::string* error);
  void createTextures();
  void createMeshes();
  GpuStream createStream(std::size_t mesh, const model::VertexStream& s);
  GpuPrimitive createPrimitive(std::size_t mesh, const model::Primitive& p);
  bool ensureTargets(int w, int h, Antialiasing aa, std::string* error);
  void deleteTargets();
  // Per-frame stages: state and lights, draw order, then one primitive per draw.
  // `backdrop`, the framebuffer holding the backdrop at this size, is copied into `target` (bound).
  // With `only`, a window rectangle (x0, y0, x1, y1) holding everything the
  // frame draws, the backdrop is copied there alone.
  void drawScene(const Camera& camera, int w, int h, unsigned target, unsigned backdrop,
                 const std::array<int, 4>* only = nullptr);
  // Before the frame's draws and before a blendAhead job (it reads the
  // blended positions the job rewrites): each cullable primitive's index
  // buffer gets the triangles that can face `camera`.
  // `centres`: the frame has one sample per pixel, at its centre, so
  // triangles between the centres can go too (facing_cull.hpp). Nothing is
  // culled where the projection cannot be trusted (projectionTrusted).
  void cullBackFaces(const Camera& camera, int w, int h, bool centres);
  // Each task's triangles that can face the camera under its clip matrix
  // (and, with `centres`, that can cover a pixel centre), into its output,
  // split with the helper.
  void cullPrimitives(std::vector<CullTask>& tasks, glm::vec2 halfViewport, bool centres);
  // Whether frames drawn with `aa` into framebuffer `target` (0: the
  // window's) have one sample per pixel. Leaves `target` bound for drawing.
  bool singleSampled(Antialiasing aa, unsigned target);
  // Whether the culling's window positions are close enough to llvmpipe's
  // (facing_cull.hpp, kTrustedProjectionError) for the cullable streams'
  // boxes placed by `world` (node matrices), seen by `camera` at `half`.
  bool projectionTrusted(const Camera& camera, glm::vec2 half, const std::vector<glm::mat4>& world) const;
  // Which node shows a cullable primitive (there is one: createPrimitive).
  std::size_t nodeOf(const GpuPrimitive& p) const;
  bool drawFrame(const Camera& camera, int width, int height, unsigned target, Antialiasing aa, std::string* error);
  // draw() at renderScale_: the frame at `scaled` pixels in windowFrame's
  // framebuffer, then scaled up into the w x h target. Nullopt, having drawn
  // nothing, when that framebuffer cannot be made.
  std::optional<bool> drawScaled(const Camera& camera, int w, int h, std::array<int, 2> scaled, unsigned target,
                                 Antialiasing aa, std::string* error);
  bool ensureBackdrop(int w, int h, bool multisampled, std::string* error);
  // FXAA over `rect` of an image in memory, split with the helper (drawImage, filterInPlace).
  void filterImage(image::Image& image, image::PixelRect rect);
  void filterInPlace(const Camera& camera, int w, int h, unsigned target);
  // The framebuffer the window's frame is drawn in (0 when it cannot be made).
  unsigned windowFrame(int w, int h);
  // Draws windowFrame's colour over all of framebuffer `target` (w x h) with `filter`.
  void copyFrame(unsigned target, int w, int h, unsigned filter);
  void setLights(const Camera& camera);
  std::vector<DrawItem> drawOrder(const Camera& camera) const;
  void drawBackdrop();
  void drawPrimitive(const DrawItem& item, unsigned& currentProgram);
  void setMaterial(const int* loc, const GpuPrimitive& p, const model::Material* m);
  bool bindWrinkleMap(const GpuPrimitive& p);
  void uploadWrinkles(GpuStream& g);
  void drawRange(const GpuPrimitive& p, const model::Material* m, const SurfaceVariant& v, int first, int count,
                 unsigned& current);
  void drawInstances(const int* loc, const GpuPrimitive& p, int first, int count);
  glm::vec4 mouthDepthPlane(const GpuPrimitive& p, const glm::mat4& world) const;
  void computeWorld(const ModelPose& pose, std::vector<glm::mat4>& world) const;
  void poseSkins();
  // The model matrix node n draws stream si with: its world matrix, or the
  // identity for a skinned stream (skinned vertices are world).
  const glm::mat4& instanceMatrix(std::size_t n, std::size_t si) const;
  // Where primitive p's rest geometry (its centre, its mouth depth) is this
  // frame: node n's world matrix, or on a skinned stream its main joint's.
  glm::mat4 partMatrix(const GpuPrimitive& p, std::size_t n) const;
  // Window-space rectangle (x0, y0, x1, y1; GL's y up) that shows the model this frame.
  std::array<int, 4> screenRect(const Camera& camera, int w, int h) const;
  static std::array<int, 4> withFilterReach(const std::array<int, 4>& rect, int w, int h);
  int uniform(unsigned program, const char* name) const { return gl_.GetUniformLocation(program, name); }

  const GlApi& gl_;
  const model::Model& model_;
  SurfacePrograms surfaces_;
  HelperThread helper_;  // the second half of blending, skinning and the image's FXAA
  image::Fxaa imageFxaa_;
  // blendAhead's job and the weights it blends (read by the helper while out).
  std::vector<std::vector<float>> aheadWeights_;
  std::vector<glm::mat4> aheadWorld_;  // the next pose's node matrices
  glm::mat4 aheadViewProjection_{1.0f};
  glm::vec2 aheadHalfViewport_{0.0f};
  bool aheadCentres_ = false;
  bool aheadTrusted_ = false;  // the ahead job may cull (projectionTrusted for the next pose)
  bool frameCentres_ = false;  // the last cullBackFaces dropped what fell between the pixel centres
  std::vector<CullTask> aheadTasks_;
  std::function<void()> aheadJob_;
  double aheadMs_ = 0.0;
  unsigned background_ = 0, fxaa_ = 0, overlay_ = 0, copy_ = 0;
  unsigned emptyVao_ = 0, overlayTexture_ = 0, whiteTexture_ = 0;
  std::vector<unsigned> textures_;
  std::vector<GpuStream> streams_;                    // flattened over meshes
  std::vector<std::vector<std::size_t>> meshStreams_;  // mesh -> indices into streams_
  std::vector<GpuPrimitive> primitives_;
  std::vector<glm::mat4> world_;
  // Per skin, this pose's joint matrices and their inverse transposes, and
  // whether they moved since the last pose (skins no stream uses stay empty).
  std::vector<std::vector<glm::mat4>> skinJoints_;
  std::vector<std::vector<glm::mat3>> skinNormals_;
  std::vector<char> skinMoved_;
  ModelPose pose_;
  Targets targets_;
  FrameStats stats_;
  bool cpuCulling_ = true;
  bool skinFlush_ = true;
  bool msaaRect_ = true;
  bool gpuFxaa_ = false;
  float renderScale_ = 1.0f;
  image::Image region_;  // filterInPlace's part of the frame
  std::vector<Culled> culledNow_;  // per primitive, cullBackFaces' output before its upload
  int packInvert_ = -1;  // GL_MESA_pack_invert: -1 untried, 0 absent, 1 works
  StageTimer noTimer_;
  StageTimer* timer_ = &noTimer_;
};

}  // namespace facsrig::render
