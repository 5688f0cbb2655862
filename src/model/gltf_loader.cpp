#include "model/gltf_loader.hpp"

#include <stb_image.h>
#include <tiny_gltf.h>

#include <sys/stat.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <set>

#include "core/input_file.hpp"
#include "core/strict_json.hpp"

namespace facsrig::model {
namespace {

namespace tg = tinygltf;

[[noreturn]] void fail(const std::string& where, const std::string& reason) { throw core::ParseError(where, reason); }

// File access for tinygltf (buffer and image uris): regular files only, within
// what is left of the byte budget (a uri naming a directory, a FIFO or
// /dev/zero is an error, not an abort or a hang), and no shell-style path
// expansion (tinygltf's default runs wordexp on the uri).
struct FileAccess {
  std::uint64_t budget;
};

bool fileExists(const std::string& path, void*) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0;
}

std::string expandPath(const std::string& path, void*) { return path; }

bool readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
  auto* access = static_cast<FileAccess*>(user);
  std::string error;
  auto text = core::readInputFile(path, access->budget, "the buffers and images of a glTF file", &error);
  if (!text) {
    if (err) *err += error + "\n";
    return false;
  }
  access->budget -= text->size();
  out->assign(text->begin(), text->end());
  return true;
}

bool refuseWrite(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err) *err += "writing is not supported\n";
  return false;
}

std::string idx(const std::string& base, std::size_t i) { return base + "/" + std::to_string(i); }

// Decodes embedded images with a size check before any pixel is allocated,
// so a PNG header claiming 100000 x 100000 is an error, not an abort.
struct ImageLoaderContext {
  int maxSize;
};

bool loadImage(tg::Image* image, const int imageIndex, std::string* err, std::string*, int, int,
               const unsigned char* bytes, int size, void* user) {
  const auto* ctx = static_cast<const ImageLoaderContext*>(user);
  int w = 0, h = 0, comp = 0;
  if (size <= 0 || !stbi_info_from_memory(bytes, size, &w, &h, &comp)) {
    if (err) *err += "/images/" + std::to_string(imageIndex) + ": not a decodable image (PNG, JPEG, ...)\n";
    return false;
  }
  if (w <= 0 || h <= 0 || w > ctx->maxSize || h > ctx->maxSize) {
    if (err)
      *err += "/images/" + std::to_string(imageIndex) + ": " + std::to_string(w) + "x" + std::to_string(h) +
              " exceeds the limit of " + std::to_string(ctx->maxSize) + " pixels per side\n";
    return false;
  }
  unsigned char* data = stbi_load_from_memory(bytes, size, &w, &h, &comp, 4);
  if (!data) {
    if (err) *err += "/images/" + std::to_string(imageIndex) + ": " + stbi_failure_reason() + "\n";
    return false;
  }
  image->width = w;
  image->height = h;
  image->component = 4;
  image->bits = 8;
  image->pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
  image->image.assign(data, data + std::size_t(w) * std::size_t(h) * 4);
  stbi_image_free(data);
  return true;
}

int componentCount(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return 1;
    case TINYGLTF_TYPE_VEC2: return 2;
    case TINYGLTF_TYPE_VEC3: return 3;
    case TINYGLTF_TYPE_VEC4: return 4;
    case TINYGLTF_TYPE_MAT4: return 16;
    default: return 0;
  }
}

int componentSize(int ct) {
  switch (ct) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_INT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0;
  }
}

float readComponent(const std::uint8_t* p, int ct, bool normalized) {
  switch (ct) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: {
      float f;
      std::memcpy(&f, p, 4);
      return std::isfinite(f) ? f : 0.0f;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? float(*p) / 255.0f : float(*p);
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      const auto v = std::int8_t(*p);
      return normalized ? std::max(float(v) / 127.0f, -1.0f) : float(v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      std::uint16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? float(v) / 65535.0f : float(v);
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      std::int16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? std::max(float(v) / 32767.0f, -1.0f) : float(v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
      std::uint32_t v;
      std::memcpy(&v, p, 4);
      return float(v);
    }
    case TINYGLTF_COMPONENT_TYPE_INT: {
      std::int32_t v;
      std::memcpy(&v, p, 4);
      return float(v);
    }
    default: return 0.0f;
  }
}

std::uint32_t readIndex(const std::uint8_t* p, int ct) {
  switch (ct) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return *p;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      std::uint16_t v;
      std::memcpy(&v, p, 2);
      return v;
    }
    default: {
      std::uint32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
  }
}

class Converter {
 public:
  Converter(const tg::Model& g, const LoadLimits& limits) : g_(g), limits_(limits) {}

  Model run() {
    Model m;
    if (g_.meshes.empty()) fail("/meshes", "the file has no mesh");
    if (g_.meshes.size() > limits_.maxMeshes)
      fail("/meshes", std::to_string(g_.meshes.size()) + " meshes exceed the limit of " + std::to_string(limits_.maxMeshes));
    if (g_.nodes.size() > limits_.maxNodes)
      fail("/nodes", std::to_string(g_.nodes.size()) + " nodes exceed the limit of " + std::to_string(limits_.maxNodes));
    checkBudget();
    textures(m);
    materials(m);
    for (std::size_t i = 0; i < g_.meshes.size(); ++i) m.meshes.push_back(mesh(i, m));
    nodes(m);
    return m;
  }

  // What decoding will cost, from the declared counts alone and before any of
  // it: a few kilobytes of sparse accessors can claim gigabytes of vertices.
  // Every accessor element read is counted (a shared accessor once per use),
  // which bounds both the memory and the time of the decode.
  // The mask accessors of a mesh's wrinkle map, as far as they are well formed
  // (the rest is reported when the map is read).
  static std::vector<int> wrinkleMasks(const tg::Mesh& gm) {
    std::vector<int> out;
    if (!gm.extras.IsObject() || !gm.extras.Has("wrinkleMap")) return out;
    const tg::Value& v = gm.extras.Get("wrinkleMap");
    if (!v.IsObject() || !v.Has("regions") || !v.Get("regions").IsArray()) return out;
    const tg::Value& r = v.Get("regions");
    for (std::size_t k = 0; k < r.ArrayLen(); ++k)
      if (r.Get(int(k)).IsObject() && r.Get(int(k)).Has("mask") && r.Get(int(k)).Get("mask").IsInt())
        out.push_back(r.Get(int(k)).Get("mask").Get<int>());
    return out;
  }

  void checkBudget() const {
    std::uint64_t bytes = 0;
    auto add = [&](int accessor, std::size_t maxCount) {
      if (accessor < 0 || std::size_t(accessor) >= g_.accessors.size()) return;  // reported when read
      const tg::Accessor& a = g_.accessors[std::size_t(accessor)];
      if (a.count > maxCount)  // the message accessorView gives
        fail("/accessors/" + std::to_string(accessor) + "/count",
             std::to_string(a.count) + " elements exceed the limit of " + std::to_string(maxCount));
      bytes += std::uint64_t(a.count) * std::uint64_t(std::max(componentCount(a.type), 1)) * 4;
    };
    for (const tg::Mesh& gm : g_.meshes) {
      std::set<std::vector<int>> seen;
      for (const tg::Primitive& gp : gm.primitives) {
        std::vector<int> key;
        for (const auto& [name, index] : gp.attributes) key.push_back(index);
        for (const auto& t : gp.targets)
          for (const auto& [name, index] : t) key.push_back(index);
        if (!seen.insert(key).second) continue;  // one vertex stream per distinct set
        for (int k : key) add(k, limits_.maxVertices);
        add(gp.indices, limits_.maxIndices);
        add(gp.indices, limits_.maxIndices);  // the triangle list is as large again
      }
      for (int mask : wrinkleMasks(gm)) add(mask, limits_.maxVertices);
    }
    if (bytes > limits_.maxDecodedBytes)
      fail("/meshes", "decoding needs " + std::to_string(bytes >> 20) + " MiB (declared accessor counts), more than the budget of " +
                          std::to_string(limits_.maxDecodedBytes >> 20) + " MiB");
  }

 private:
  // A view of one accessor's bytes, validated.
  struct View {
    const std::uint8_t* data = nullptr;  // null: all zeros (sparse without bufferView)
    std::size_t stride = 0, count = 0;
    int componentType = 0, components = 0;
    bool normalized = false;
  };

  const std::uint8_t* bufferViewBytes(int bvIndex, std::uint64_t offset, std::uint64_t need, const std::string& where,
                                      std::size_t* stride = nullptr) const {
    if (bvIndex < 0 || std::size_t(bvIndex) >= g_.bufferViews.size())
      fail(where, "bufferView " + std::to_string(bvIndex) + " does not exist");
    const tg::BufferView& bv = g_.bufferViews[std::size_t(bvIndex)];
    const std::string bvWhere = "/bufferViews/" + std::to_string(bvIndex);
    if (bv.buffer < 0 || std::size_t(bv.buffer) >= g_.buffers.size())
      fail(bvWhere, "buffer " + std::to_string(bv.buffer) + " does not exist");
    const tg::Buffer& buf = g_.buffers[std::size_t(bv.buffer)];
    if (std::uint64_t(bv.byteOffset) + std::uint64_t(bv.byteLength) > buf.data.size())
      fail(bvWhere, "bytes " + std::to_string(bv.byteOffset) + "+" + std::to_string(bv.byteLength) +
                        " lie past the end of buffer " + std::to_string(bv.buffer) + " (" +
                        std::to_string(buf.data.size()) + " bytes)");
    if (offset + need > bv.byteLength)
      fail(where, "reads " + std::to_string(offset + need) + " bytes, past the end of bufferView " +
                      std::to_string(bvIndex) + " (" + std::to_string(bv.byteLength) + " bytes)");
    if (stride) *stride = bv.byteStride;
    return buf.data.data() + bv.byteOffset + offset;
  }

  View accessorView(int index, const std::string& where, std::size_t maxCount) const {
    if (index < 0 || std::size_t(index) >= g_.accessors.size())
      fail(where, "accessor " + std::to_string(index) + " does not exist");
    const tg::Accessor& a = g_.accessors[std::size_t(index)];
    const std::string aw = "/accessors/" + std::to_string(index);
    View v;
    v.components = componentCount(a.type);
    const int cs = componentSize(a.componentType);
    if (v.components == 0) fail(aw + "/type", "unknown accessor type");
    if (cs == 0) fail(aw + "/componentType", "unknown component type " + std::to_string(a.componentType));
    if (a.count > maxCount)
      fail(aw + "/count", std::to_string(a.count) + " elements exceed the limit of " + std::to_string(maxCount));
    v.componentType = a.componentType;
    v.normalized = a.normalized;
    v.count = a.count;
    const std::size_t elem = std::size_t(cs) * std::size_t(v.components);
    if (a.bufferView < 0) {
      if (!a.sparse.isSparse) fail(aw, "has neither a bufferView nor sparse values");
      return v;
    }
    std::size_t bvStride = 0;
    bufferViewBytes(a.bufferView, 0, 0, aw, &bvStride);
    v.stride = bvStride ? bvStride : elem;
    if (v.stride < elem) fail("/bufferViews/" + std::to_string(a.bufferView) + "/byteStride", "smaller than an element");
    const std::uint64_t need = a.count ? std::uint64_t(v.stride) * (a.count - 1) + elem : 0;
    v.data = bufferViewBytes(a.bufferView, a.byteOffset, need, aw);
    return v;
  }

  // Reads an accessor as floats (components per element), sparse values applied.
  std::vector<float> readFloats(int index, int wantComponents, const std::string& where, std::size_t maxCount) const {
    const View v = accessorView(index, where, maxCount);
    if (v.components != wantComponents)
      fail("/accessors/" + std::to_string(index) + "/type",
           "has " + std::to_string(v.components) + " components, expected " + std::to_string(wantComponents) +
               " for " + where);
    const int cs = componentSize(v.componentType);
    std::vector<float> out(v.count * std::size_t(v.components), 0.0f);
    if (v.data)
      for (std::size_t i = 0; i < v.count; ++i)
        for (int c = 0; c < v.components; ++c)
          out[i * std::size_t(v.components) + std::size_t(c)] =
              readComponent(v.data + i * v.stride + std::size_t(c * cs), v.componentType, v.normalized);
    applySparse(index, v, out);
    return out;
  }

  void applySparse(int index, const View& v, std::vector<float>& out) const {
    const tg::Accessor& a = g_.accessors[std::size_t(index)];
    if (!a.sparse.isSparse) return;
    const std::string sw = "/accessors/" + std::to_string(index) + "/sparse";
    if (a.sparse.count < 0 || std::size_t(a.sparse.count) > v.count)
      fail(sw + "/count", std::to_string(a.sparse.count) + " is more than the accessor's " + std::to_string(v.count));
    const std::size_t n = std::size_t(a.sparse.count);
    const int ict = a.sparse.indices.componentType;
    if (ict != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && ict != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        ict != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
      fail(sw + "/indices/componentType", "must be an unsigned integer type");
    if (a.sparse.indices.byteOffset < 0 || a.sparse.values.byteOffset < 0) fail(sw, "negative byteOffset");
    const std::size_t is = std::size_t(componentSize(ict));
    const std::uint8_t* ip =
        bufferViewBytes(a.sparse.indices.bufferView, std::uint64_t(a.sparse.indices.byteOffset), n * is, sw + "/indices");
    const int cs = componentSize(v.componentType);
    const std::size_t elem = std::size_t(cs) * std::size_t(v.components);
    const std::uint8_t* vp =
        bufferViewBytes(a.sparse.values.bufferView, std::uint64_t(a.sparse.values.byteOffset), n * elem, sw + "/values");
    for (std::size_t k = 0; k < n; ++k) {
      const std::uint32_t target = readIndex(ip + k * is, ict);
      if (target >= v.count)
        fail(idx(sw + "/indices", k), "index " + std::to_string(target) + " is out of range (count " +
                                          std::to_string(v.count) + ")");
      for (int c = 0; c < v.components; ++c)
        out[std::size_t(target) * std::size_t(v.components) + std::size_t(c)] =
            readComponent(vp + k * elem + std::size_t(c * cs), v.componentType, v.normalized);
    }
  }

  std::vector<std::uint32_t> readIndices(int index, const std::string& where, std::size_t vertexCount) const {
    const View v = accessorView(index, where, limits_.maxIndices);
    if (v.components != 1) fail(where, "index accessor must be SCALAR");
    if (v.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
        v.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        v.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
      fail(where, "index accessor must be an unsigned integer type");
    std::vector<float> dummy;
    std::vector<std::uint32_t> out(v.count, 0);
    if (v.data)
      for (std::size_t i = 0; i < v.count; ++i) out[i] = readIndex(v.data + i * v.stride, v.componentType);
    if (g_.accessors[std::size_t(index)].sparse.isSparse) {
      std::vector<float> f(out.begin(), out.end());
      applySparse(index, v, f);
      for (std::size_t i = 0; i < f.size(); ++i) out[i] = std::uint32_t(f[i]);
    }
    for (std::size_t i = 0; i < out.size(); ++i)
      if (out[i] >= vertexCount)
        fail(where, "index " + std::to_string(out[i]) + " at element " + std::to_string(i) +
                        " is out of range (" + std::to_string(vertexCount) + " vertices)");
    return out;
  }

  int textureIndex(int t, const std::string& where) const {
    if (t < 0) return -1;
    if (std::size_t(t) >= g_.textures.size()) fail(where, "texture " + std::to_string(t) + " does not exist");
    return t;
  }

  void textures(Model& m) const {
    for (std::size_t i = 0; i < g_.textures.size(); ++i) {
      const tg::Texture& t = g_.textures[i];
      const std::string w = idx("/textures", i);
      Texture out;
      out.name = t.name;
      if (t.source < 0 || std::size_t(t.source) >= g_.images.size())
        fail(w + "/source", "image " + std::to_string(t.source) + " does not exist");
      const tg::Image& img = g_.images[std::size_t(t.source)];
      const std::string iw = idx("/images", std::size_t(t.source));
      if (img.width <= 0 || img.height <= 0 || img.width > limits_.maxTextureSize || img.height > limits_.maxTextureSize)
        fail(iw, "image size " + std::to_string(img.width) + "x" + std::to_string(img.height) + " is not usable");
      if (img.bits != 8 && img.bits != 16) fail(iw, "unsupported bit depth " + std::to_string(img.bits));
      const std::size_t px = std::size_t(img.width) * std::size_t(img.height);
      const std::size_t bytesPer = std::size_t(img.bits / 8);
      if (img.component < 1 || img.component > 4 || img.image.size() < px * std::size_t(img.component) * bytesPer)
        fail(iw, "decoded pixel data is incomplete");
      out.width = img.width;
      out.height = img.height;
      out.rgba.resize(px * 4);
      for (std::size_t p = 0; p < px; ++p) {
        std::uint8_t c[4] = {0, 0, 0, 255};
        for (int k = 0; k < img.component; ++k) {
          const std::size_t at = (p * std::size_t(img.component) + std::size_t(k)) * bytesPer;
          c[k] = bytesPer == 2 ? img.image[at + 1] : img.image[at];  // 16-bit little endian: high byte
        }
        if (img.component == 1 || img.component == 2) {
          const std::uint8_t a = img.component == 2 ? c[1] : 255;
          c[1] = c[2] = c[0];
          c[3] = a;
        }
        std::memcpy(&out.rgba[p * 4], c, 4);
      }
      if (t.sampler >= 0) {
        if (std::size_t(t.sampler) >= g_.samplers.size())
          fail(w + "/sampler", "sampler " + std::to_string(t.sampler) + " does not exist");
        const tg::Sampler& s = g_.samplers[std::size_t(t.sampler)];
        out.clampS = s.wrapS == TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE;
        out.clampT = s.wrapT == TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE;
        out.nearest = s.magFilter == TINYGLTF_TEXTURE_FILTER_NEAREST;
      }
      m.textures.push_back(std::move(out));
    }
  }

  void materials(Model& m) const {
    for (std::size_t i = 0; i < g_.materials.size(); ++i) {
      const tg::Material& s = g_.materials[i];
      const std::string w = idx("/materials", i);
      Material out;
      out.name = s.name;
      const auto& pbr = s.pbrMetallicRoughness;
      if (pbr.baseColorFactor.size() == 4)
        out.baseColor = glm::vec4(float(pbr.baseColorFactor[0]), float(pbr.baseColorFactor[1]),
                                  float(pbr.baseColorFactor[2]), float(pbr.baseColorFactor[3]));
      out.baseColor = glm::clamp(out.baseColor, glm::vec4(0.0f), glm::vec4(1.0f));
      out.baseColorTexture = textureIndex(pbr.baseColorTexture.index, w + "/pbrMetallicRoughness/baseColorTexture");
      out.normalTexture = textureIndex(s.normalTexture.index, w + "/normalTexture");
      out.normalScale = std::isfinite(s.normalTexture.scale) ? float(s.normalTexture.scale) : 1.0f;
      out.roughness = std::clamp(float(pbr.roughnessFactor), 0.0f, 1.0f);
      out.metallic = std::clamp(float(pbr.metallicFactor), 0.0f, 1.0f);
      if (s.emissiveFactor.size() == 3)
        out.emissive = glm::clamp(glm::vec3(float(s.emissiveFactor[0]), float(s.emissiveFactor[1]),
                                            float(s.emissiveFactor[2])),
                                  glm::vec3(0.0f), glm::vec3(1.0f));
      if (s.alphaMode == "BLEND") out.alphaMode = AlphaMode::Blend;
      else if (s.alphaMode == "MASK") out.alphaMode = AlphaMode::Mask;
      else if (s.alphaMode != "OPAQUE" && !s.alphaMode.empty())
        fail(w + "/alphaMode", "\"" + s.alphaMode + "\" is not OPAQUE, MASK or BLEND");
      out.alphaCutoff = float(s.alphaCutoff);
      out.doubleSided = s.doubleSided;
      m.materials.push_back(out);
    }
  }

  std::vector<glm::vec3> vec3s(const std::vector<float>& f) const {
    std::vector<glm::vec3> out(f.size() / 3);
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = {f[3 * i], f[3 * i + 1], f[3 * i + 2]};
    return out;
  }

  static int attribute(const tg::Primitive& p, const char* name) {
    auto it = p.attributes.find(name);
    return it == p.attributes.end() ? -1 : it->second;
  }

  std::vector<std::string> targetNames(const tg::Mesh& gm, std::size_t targetCount, const std::string& w) const {
    std::vector<std::string> names;
    if (gm.extras.IsObject() && gm.extras.Has("targetNames")) {
      const tg::Value& v = gm.extras.Get("targetNames");
      if (!v.IsArray()) fail(w + "/extras/targetNames", "must be an array of strings");
      for (std::size_t k = 0; k < v.ArrayLen(); ++k) {
        if (!v.Get(int(k)).IsString()) fail(idx(w + "/extras/targetNames", k), "must be a string");
        names.push_back(v.Get(int(k)).Get<std::string>());
      }
      if (names.size() != targetCount)
        fail(w + "/extras/targetNames", std::to_string(names.size()) + " names for " + std::to_string(targetCount) +
                                            " morph targets");
      std::set<std::string> unique(names.begin(), names.end());
      if (unique.size() != names.size()) fail(w + "/extras/targetNames", "names are not unique");
    } else {
      for (std::size_t k = 0; k < targetCount; ++k) names.push_back("target" + std::to_string(k));
    }
    return names;
  }

  Mesh mesh(std::size_t mi, const Model& m) const {
    const tg::Mesh& gm = g_.meshes[mi];
    const std::string w = idx("/meshes", mi);
    Mesh out;
    out.name = gm.name.empty() ? "mesh" + std::to_string(mi) : gm.name;
    if (gm.primitives.empty()) fail(w + "/primitives", "mesh has no primitives");
    const std::size_t targetCount = gm.primitives[0].targets.size();
    if (targetCount > limits_.maxTargets)
      fail(w + "/primitives/0/targets", std::to_string(targetCount) + " morph targets exceed the limit of " +
                                            std::to_string(limits_.maxTargets));
    out.targetNames = targetNames(gm, targetCount, w);
    out.defaultWeights.assign(targetCount, 0.0f);
    for (std::size_t k = 0; k < gm.weights.size() && k < targetCount; ++k)
      out.defaultWeights[k] = std::isfinite(gm.weights[k]) ? float(gm.weights[k]) : 0.0f;

    std::map<std::vector<int>, std::size_t> streamByKey;
    std::vector<bool> hasNormals;
    for (std::size_t pi = 0; pi < gm.primitives.size(); ++pi) {
      const tg::Primitive& gp = gm.primitives[pi];
      const std::string pw = idx(w + "/primitives", pi);
      if (gp.targets.size() != targetCount)
        fail(pw + "/targets", std::to_string(gp.targets.size()) + " targets, but primitive 0 has " +
                                  std::to_string(targetCount));
      const int mode = gp.mode < 0 ? TINYGLTF_MODE_TRIANGLES : gp.mode;
      if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP && mode != TINYGLTF_MODE_TRIANGLE_FAN)
        continue;  // points and lines: nothing to shade
      const int pos = attribute(gp, "POSITION");
      if (pos < 0) fail(pw + "/attributes", "no POSITION attribute");
      std::vector<int> key{pos, attribute(gp, "NORMAL"), attribute(gp, "TEXCOORD_0"), attribute(gp, "TANGENT")};
      for (const auto& t : gp.targets) {
        auto a = t.find("POSITION");
        auto b = t.find("NORMAL");
        key.push_back(a == t.end() ? -1 : a->second);
        key.push_back(b == t.end() ? -1 : b->second);
      }
      key.push_back(attribute(gp, "JOINTS_0"));
      key.push_back(attribute(gp, "WEIGHTS_0"));
      auto [it, inserted] = streamByKey.emplace(key, out.streams.size());
      if (inserted) {
        out.streams.push_back(stream(gp, key, pw));
        hasNormals.push_back(key[1] >= 0);
      }
      Primitive prim;
      prim.stream = it->second;
      const std::size_t nv = out.streams[prim.stream].positions.size();
      std::vector<std::uint32_t> raw;
      if (gp.indices >= 0) {
        raw = readIndices(gp.indices, pw + "/indices", nv);
      } else {
        raw.resize(nv);
        for (std::size_t v = 0; v < nv; ++v) raw[v] = std::uint32_t(v);
      }
      prim.indices = triangleList(raw, mode);
      if (gp.material >= 0) {
        if (std::size_t(gp.material) >= m.materials.size())
          fail(pw + "/material", "material " + std::to_string(gp.material) + " does not exist");
        prim.material = gp.material;
      }
      out.primitives.push_back(std::move(prim));
    }
    for (std::size_t s = 0; s < out.streams.size(); ++s)
      if (!hasNormals[s]) generateNormals(out, s);
    wrinkleMap(gm, w, out, m);
    return out;
  }

  static std::vector<std::uint32_t> triangleList(const std::vector<std::uint32_t>& raw, int mode) {
    if (mode == TINYGLTF_MODE_TRIANGLES) {
      std::vector<std::uint32_t> t(raw.begin(), raw.begin() + std::ptrdiff_t(raw.size() / 3 * 3));
      return t;
    }
    std::vector<std::uint32_t> t;
    for (std::size_t i = 2; i < raw.size(); ++i) {
      if (mode == TINYGLTF_MODE_TRIANGLE_FAN) t.insert(t.end(), {raw[0], raw[i - 1], raw[i]});
      else if (i % 2 == 0) t.insert(t.end(), {raw[i - 2], raw[i - 1], raw[i]});
      else t.insert(t.end(), {raw[i - 1], raw[i - 2], raw[i]});
    }
    return t;
  }

  static void generateNormals(Mesh& mesh, std::size_t s) {
    VertexStream& vs = mesh.streams[s];
    vs.normals.assign(vs.positions.size(), glm::vec3(0.0f));
    for (const Primitive& p : mesh.primitives) {
      if (p.stream != s) continue;
      for (std::size_t i = 0; i + 2 < p.indices.size(); i += 3) {
        const glm::vec3 &a = vs.positions[p.indices[i]], &b = vs.positions[p.indices[i + 1]],
                        &c = vs.positions[p.indices[i + 2]];
        const glm::vec3 n = glm::cross(b - a, c - a);
        for (int k = 0; k < 3; ++k) vs.normals[p.indices[i + std::size_t(k)]] += n;
      }
    }
    for (glm::vec3& n : vs.normals) n = glm::length(n) > 0.0f ? glm::normalize(n) : glm::vec3(0, 0, 1);
  }

  // Dense morph targets (exporters write every vertex, and scanned shapes
  // such as ICT-FaceKit's move every vertex a little) would be blended in
  // full every frame. A vertex is kept in a target when its delta could show:
  // a position delta over a millionth of the rest bounds' diagonal (a
  // hundredth of a pixel at 8192 px across the model, the largest image
  // facsrig renders) or a normal delta over 1e-4 (a fortieth of an 8-bit
  // shading level); smaller ones are dropped on load.
  struct MorphTolerance {
    float position = 0.0f, normal = 1e-4f;
  };
  static MorphTolerance morphTolerance(const std::vector<glm::vec3>& positions) {
    if (positions.empty()) return {};
    glm::vec3 lo = positions.front(), hi = positions.front();
    for (const glm::vec3& p : positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
    return {glm::length(hi - lo) * 1e-6f, 1e-4f};
  }

  VertexStream stream(const tg::Primitive& gp, const std::vector<int>& key, const std::string& pw) const {
    VertexStream s;
    s.positions = vec3s(readFloats(key[0], 3, pw + "/attributes/POSITION", limits_.maxVertices));
    const std::size_t n = s.positions.size();
    if (n == 0) fail(pw + "/attributes/POSITION", "has no vertices");
    auto sameCount = [&](std::size_t got, const std::string& what) { countMatches(got, n, pw + what); };
    if (key[1] >= 0) {
      s.normals = vec3s(readFloats(key[1], 3, pw + "/attributes/NORMAL", limits_.maxVertices));
      sameCount(s.normals.size(), "/attributes/NORMAL");
      for (glm::vec3& v : s.normals) v = glm::length(v) > 1e-12f ? glm::normalize(v) : glm::vec3(0, 0, 1);
    }
    if (key[2] >= 0) {
      const auto f = readFloats(key[2], 2, pw + "/attributes/TEXCOORD_0", limits_.maxVertices);
      sameCount(f.size() / 2, "/attributes/TEXCOORD_0");
      s.uvs.resize(n);
      for (std::size_t i = 0; i < n; ++i) s.uvs[i] = {f[2 * i], f[2 * i + 1]};
    } else {
      s.uvs.assign(n, glm::vec2(0.0f));
    }
    if (key[3] >= 0) {
      const auto f = readFloats(key[3], 4, pw + "/attributes/TANGENT", limits_.maxVertices);
      sameCount(f.size() / 4, "/attributes/TANGENT");
      s.tangents.resize(n);
      for (std::size_t i = 0; i < n; ++i) s.tangents[i] = {f[4 * i], f[4 * i + 1], f[4 * i + 2], f[4 * i + 3]};
    }
    const MorphTolerance tol = morphTolerance(s.positions);
    for (std::size_t t = 0; t < gp.targets.size(); ++t) {
      const std::string tw = idx(pw + "/targets", t);
      std::vector<glm::vec3> dp(n, glm::vec3(0.0f)), dn;
      const int pa = key[4 + 2 * t], na = key[5 + 2 * t];
      if (pa >= 0) {
        dp = vec3s(readFloats(pa, 3, tw + "/POSITION", limits_.maxVertices));
        sameCount(dp.size(), "/targets/" + std::to_string(t) + "/POSITION");
      }
      if (na >= 0) {
        dn = vec3s(readFloats(na, 3, tw + "/NORMAL", limits_.maxVertices));
        sameCount(dn.size(), "/targets/" + std::to_string(t) + "/NORMAL");
      }
      MorphDelta d;
      for (std::size_t v = 0; v < n; ++v) {
        const bool movesP = glm::length(dp[v]) > tol.position;
        const bool movesN = !dn.empty() && glm::length(dn[v]) > tol.normal;
        if (!movesP && !movesN) continue;
        d.vertex.push_back(std::uint32_t(v));
        d.position.push_back(dp[v]);
        if (!dn.empty()) d.normal.push_back(dn[v]);
      }
      s.targets.push_back(std::move(d));
    }
    skinAttributes(s, key[key.size() - 2], key[key.size() - 1], pw);
    return s;
  }

  // Every attribute of a vertex stream has one element per POSITION.
  static void countMatches(std::size_t got, std::size_t positions, const std::string& where) {
    if (got != positions)
      fail(where, std::to_string(got) + " elements, but POSITION has " + std::to_string(positions));
  }

  // JOINTS_0 (unsigned byte or short) and WEIGHTS_0 (float or normalized
  // unsigned), both or neither. Weights are scaled to sum to 1; a vertex
  // whose weights are all 0 follows its first joint.
  void skinAttributes(VertexStream& s, int joints, int weights, const std::string& pw) const {
    if (joints < 0 && weights < 0) return;
    if (joints < 0 || weights < 0)
      fail(pw + "/attributes", joints < 0 ? "WEIGHTS_0 without JOINTS_0" : "JOINTS_0 without WEIGHTS_0");
    const std::size_t n = s.positions.size();
    const std::string jw = pw + "/attributes/JOINTS_0", ww = pw + "/attributes/WEIGHTS_0";
    const View jv = accessorView(joints, jw, limits_.maxVertices);
    if ((jv.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
         jv.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) || jv.normalized)
      fail(jw, "must be unsigned bytes or shorts, not normalized");
    const View wv = accessorView(weights, ww, limits_.maxVertices);
    if (wv.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT &&
        !(wv.normalized && (wv.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                            wv.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT)))
      fail(ww, "must be floats or normalized unsigned bytes or shorts");
    const std::vector<float> j = readFloats(joints, 4, jw, limits_.maxVertices);
    const std::vector<float> w = readFloats(weights, 4, ww, limits_.maxVertices);
    countMatches(j.size() / 4, n, jw);
    countMatches(w.size() / 4, n, ww);
    s.joints.resize(n);
    s.weights.resize(n);
    for (std::size_t v = 0; v < n; ++v) {
      glm::vec4 wt(w[4 * v], w[4 * v + 1], w[4 * v + 2], w[4 * v + 3]);
      for (int c = 0; c < 4; ++c)
        if (!std::isfinite(wt[c]) || wt[c] < 0.0f)
          fail(ww, "vertex " + std::to_string(v) + ": weights must be finite and not negative");
      // Scaled by the largest first: four huge finite weights must not sum to infinity.
      const float top = std::max(std::max(wt.x, wt.y), std::max(wt.z, wt.w));
      if (top > 0.0f) wt /= top;
      const float sum = wt.x + wt.y + wt.z + wt.w;
      s.weights[v] = sum > 0.0f ? wt / sum : glm::vec4(1, 0, 0, 0);
      for (int c = 0; c < 4; ++c) s.joints[v][c] = std::uint16_t(j[4 * v + std::size_t(c)]);
    }
  }

  // mesh.extras.wrinkleMap (docs/face.md "Wrinkle map"): {normalTexture, regions:
  // [{name, targets: {name: gain}, mask: accessor}]}; the mask is a SCALAR
  // accessor with one weight in [0, 1] per vertex of the mesh's stream.
  void wrinkleMap(const tg::Mesh& gm, const std::string& w, Mesh& out, const Model& m) const {
    if (!gm.extras.IsObject()) return;
    if (gm.extras.Has("wrinkles"))
      fail(w + "/extras/wrinkles", "per-target wrinkle maps are no longer read; use extras.wrinkleMap (docs/face.md)");
    if (!gm.extras.Has("wrinkleMap")) return;
    const tg::Value& v = gm.extras.Get("wrinkleMap");
    const std::string ww = w + "/extras/wrinkleMap";
    if (!v.IsObject() || !v.Has("normalTexture") || !v.Has("regions"))
      fail(ww, "must be an object with \"normalTexture\" and \"regions\"");
    const tg::Value& tex = v.Get("normalTexture");
    if (!tex.IsInt() || tex.Get<int>() < 0 || std::size_t(tex.Get<int>()) >= m.textures.size())
      fail(ww + "/normalTexture", "must be a texture index (0-" + std::to_string(int(m.textures.size()) - 1) + ")");
    if (out.streams.empty()) fail(ww, "the mesh has no triangles to wrinkle");
    const std::size_t nv = out.streams.front().positions.size();
    for (const VertexStream& st : out.streams)
      if (st.positions.size() != nv)
        fail(ww, "the mesh's primitives must share one vertex count (the masks index it), found " +
                     std::to_string(nv) + " and " + std::to_string(st.positions.size()));
    const tg::Value& regions = v.Get("regions");
    if (!regions.IsArray()) fail(ww + "/regions", "must be an array of {name, targets, mask}");
    // Each region reads a whole-mesh mask: a hostile file could ask for millions.
    constexpr std::size_t kMaxRegions = 256;
    if (regions.ArrayLen() > kMaxRegions)
      fail(ww + "/regions", std::to_string(regions.ArrayLen()) + " regions, at most " + std::to_string(kMaxRegions));
    out.wrinkleMap.texture = tex.Get<int>();
    for (std::size_t k = 0; k < regions.ArrayLen(); ++k)
      out.wrinkleMap.regions.push_back(wrinkleRegion(regions.Get(int(k)), idx(ww + "/regions", k), out, nv));
  }

  WrinkleRegion wrinkleRegion(const tg::Value& e, const std::string& rw, const Mesh& out, std::size_t nv) const {
    if (!e.IsObject() || !e.Has("name") || !e.Has("targets") || !e.Has("mask"))
      fail(rw, "must be an object with \"name\", \"targets\" and \"mask\"");
    WrinkleRegion r;
    if (!e.Get("name").IsString()) fail(rw + "/name", "must be a string");
    r.name = e.Get("name").Get<std::string>();
    const tg::Value& t = e.Get("targets");
    if (!t.IsObject() || t.Keys().empty()) fail(rw + "/targets", "must be an object of target name: gain");
    for (const std::string& name : t.Keys()) {
      auto it = std::find(out.targetNames.begin(), out.targetNames.end(), name);
      if (it == out.targetNames.end()) fail(rw + "/targets/" + name, "no morph target named \"" + name + "\"");
      const tg::Value& g = t.Get(name);
      if (!g.IsNumber() || !std::isfinite(g.GetNumberAsDouble()) || std::abs(g.GetNumberAsDouble()) > 100.0)
        fail(rw + "/targets/" + name, "gain must be a number in [-100, 100]");
      r.drives.push_back({std::size_t(it - out.targetNames.begin()), float(g.GetNumberAsDouble())});
    }
    const tg::Value& mk = e.Get("mask");
    if (!mk.IsInt() || mk.Get<int>() < 0) fail(rw + "/mask", "must be an accessor index");
    const std::vector<float> mask = readFloats(mk.Get<int>(), 1, rw + "/mask", limits_.maxVertices);
    if (mask.size() != nv)
      fail(rw + "/mask", std::to_string(mask.size()) + " elements, but the mesh has " + std::to_string(nv) + " vertices");
    for (std::size_t i = 0; i < nv; ++i) {
      if (!(mask[i] >= 0.0f && mask[i] <= 1.0f))
        fail(rw + "/mask", "weight " + std::to_string(mask[i]) + " at vertex " + std::to_string(i) + " is outside [0, 1]");
      if (mask[i] > 0.0f) r.vertex.push_back(std::uint32_t(i)), r.weight.push_back(mask[i]);
    }
    return r;
  }

  // Nodes in named steps: each node's fields, the parent links, the forest
  // check, the scene's roots, and a node for each mesh when none is shown.
  void nodes(Model& m) const {
    m.nodes.resize(g_.nodes.size());
    for (std::size_t i = 0; i < g_.nodes.size(); ++i) {
      node(i, m);
      children(i, m);
    }
    checkForest(m);
    skins(m);
    chooseRoots(m);
    addBareMeshNodes(m);
  }

  // Skins: existing, distinct joint nodes (so a skin has at most as many
  // joints as the file has nodes), one finite FLOAT inverse bind matrix per
  // joint, every matrix read counted against the decode budget.
  void skins(Model& m) const {
    if (g_.skins.size() > limits_.maxNodes)
      fail("/skins", std::to_string(g_.skins.size()) + " skins exceed the limit of " + std::to_string(limits_.maxNodes));
    std::uint64_t bytes = 0;
    std::vector<std::size_t> seenIn(m.nodes.size(), SIZE_MAX);  // the skin a node was last seen in as a joint
    for (std::size_t i = 0; i < g_.skins.size(); ++i) {
      const tg::Skin& gs = g_.skins[i];
      const std::string w = idx("/skins", i);
      Skin out;
      out.name = gs.name;
      if (gs.joints.empty()) fail(w + "/joints", "a skin needs at least one joint");
      for (std::size_t k = 0; k < gs.joints.size(); ++k) {
        const int j = gs.joints[k];
        if (j < 0 || std::size_t(j) >= m.nodes.size()) fail(idx(w + "/joints", k), "node " + std::to_string(j) + " does not exist");
        if (seenIn[std::size_t(j)] == i) fail(idx(w + "/joints", k), "node " + std::to_string(j) + " is already a joint of this skin");
        seenIn[std::size_t(j)] = i;
        out.joints.push_back(j);
      }
      out.inverseBind.assign(out.joints.size(), glm::mat4(1.0f));
      bytes += std::uint64_t(out.joints.size()) * (sizeof(glm::mat4) + sizeof(int));
      const std::string iw = w + "/inverseBindMatrices";
      const bool matrices = gs.inverseBindMatrices >= 0;
      if (matrices && std::size_t(gs.inverseBindMatrices) < g_.accessors.size()) {  // else readFloats says so
        const tg::Accessor& a = g_.accessors[std::size_t(gs.inverseBindMatrices)];
        if (a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT) fail(iw, "must be FLOAT matrices");
        bytes += std::uint64_t(a.count) * 64;
      }
      // Counted before anything is read.
      if (bytes > limits_.maxDecodedBytes)
        fail(matrices ? iw : w, "the skins need more than the decode budget of " +
                                    std::to_string(limits_.maxDecodedBytes >> 20) + " MiB");
      if (matrices) {
        const std::vector<float> f = readFloats(gs.inverseBindMatrices, 16, iw, limits_.maxNodes);
        if (f.size() / 16 < out.joints.size())
          fail(iw, std::to_string(f.size() / 16) + " matrices for " + std::to_string(out.joints.size()) + " joints");
        for (std::size_t k = 0; k < out.joints.size(); ++k)
          for (int c = 0; c < 16; ++c) {
            const float x = f[16 * k + std::size_t(c)];
            if (!std::isfinite(x)) fail(iw, "matrix " + std::to_string(k) + " is not finite");
            out.inverseBind[k][c / 4][c % 4] = x;
          }
      }
      m.skins.push_back(std::move(out));
    }
    checkSkinnedMeshes(m);
  }

  // Each mesh with joints is skinned once (facsrig keeps one skinned copy of
  // its vertices), so every node showing it has the same skin, and that
  // skin holds every joint its vertices weight.
  static void checkSkinnedMeshes(const Model& m) {
    std::vector<int> highest(m.meshes.size(), -1);  // the highest weighted joint of each mesh, -1: no joints
    for (std::size_t mi = 0; mi < m.meshes.size(); ++mi)
      for (const VertexStream& s : m.meshes[mi].streams)
        for (std::size_t v = 0; v < s.joints.size(); ++v)
          for (int c = 0; c < 4; ++c)
            if (s.weights[v][c] > 0.0f) highest[mi] = std::max(highest[mi], int(s.joints[v][c]));
    std::vector<int> skinOf(m.meshes.size(), -2), firstNode(m.meshes.size(), -1);  // -2: not shown yet
    for (std::size_t i = 0; i < m.nodes.size(); ++i) {
      const Node& n = m.nodes[i];
      if (n.mesh < 0) continue;
      const auto mi = std::size_t(n.mesh);
      const std::string w = idx("/nodes", i) + "/skin";
      if (highest[mi] < 0) continue;  // no joints: drawn with the node's transform, skin or not
      if (skinOf[mi] == -2) skinOf[mi] = n.skin, firstNode[mi] = int(i);
      else if (skinOf[mi] != n.skin)
        fail(w, "mesh " + std::to_string(mi) + " is skinned, and node " + std::to_string(firstNode[mi]) +
                    " shows it with " + (skinOf[mi] < 0 ? "no skin" : "skin " + std::to_string(skinOf[mi])) +
                    "; every node showing a skinned mesh needs the same skin");
      if (n.skin < 0) continue;
      const std::size_t joints = m.skins[std::size_t(n.skin)].joints.size();
      if (std::size_t(highest[mi]) >= joints)
        fail(w, "mesh " + std::to_string(mi) + " uses joint " + std::to_string(highest[mi]) + ", skin " +
                    std::to_string(n.skin) + " has " + std::to_string(joints));
    }
  }

  // Name, mesh and transform of node i; every array has its glTF size and finite numbers.
  void node(std::size_t i, Model& m) const {
    const tg::Node& gn = g_.nodes[i];
    const std::string w = idx("/nodes", i);
    Node& n = m.nodes[i];
    n.name = gn.name;
    if (gn.mesh >= 0) {
      if (std::size_t(gn.mesh) >= m.meshes.size()) fail(w + "/mesh", "mesh " + std::to_string(gn.mesh) + " does not exist");
      n.mesh = gn.mesh;
    }
    if (gn.skin >= 0) {
      if (std::size_t(gn.skin) >= g_.skins.size()) fail(w + "/skin", "skin " + std::to_string(gn.skin) + " does not exist");
      n.skin = gn.skin;
    }
    auto finite = [&](const std::vector<double>& v, std::size_t size, const std::string& what) {
      if (v.empty()) return false;
      if (v.size() != size) fail(w + "/" + what, "must have " + std::to_string(size) + " numbers");
      for (double d : v)
        if (!std::isfinite(d)) fail(w + "/" + what, "must be finite");
      return true;
    };
    if (finite(gn.matrix, 16, "matrix")) {
      n.hasMatrix = true;
      for (int c = 0; c < 16; ++c) n.matrix[c / 4][c % 4] = float(gn.matrix[std::size_t(c)]);
    }
    if (finite(gn.translation, 3, "translation"))
      n.translation = {float(gn.translation[0]), float(gn.translation[1]), float(gn.translation[2])};
    if (finite(gn.rotation, 4, "rotation")) {
      // glTF stores x, y, z, w; glm::quat's constructor takes w first.
      n.rotation = glm::quat(float(gn.rotation[3]), float(gn.rotation[0]), float(gn.rotation[1]), float(gn.rotation[2]));
      n.rotation = glm::length(n.rotation) > 1e-6f ? glm::normalize(n.rotation) : glm::quat(1, 0, 0, 0);
    }
    if (finite(gn.scale, 3, "scale")) n.scale = {float(gn.scale[0]), float(gn.scale[1]), float(gn.scale[2])};
  }

  // Node i's children: existing nodes, not itself, each with one parent only.
  void children(std::size_t i, Model& m) const {
    const tg::Node& gn = g_.nodes[i];
    const std::string w = idx("/nodes", i);
    for (std::size_t c = 0; c < gn.children.size(); ++c) {
      const int child = gn.children[c];
      if (child < 0 || std::size_t(child) >= g_.nodes.size())
        fail(idx(w + "/children", c), "node " + std::to_string(child) + " does not exist");
      if (std::size_t(child) == i) fail(idx(w + "/children", c), "a node cannot be its own child");
      if (m.nodes[std::size_t(child)].parent >= 0)
        fail(idx(w + "/children", c), "node " + std::to_string(child) + " already has a parent");
      m.nodes[std::size_t(child)].parent = int(i);
      m.nodes[i].children.push_back(child);
    }
  }

  // Every node has at most one parent (checked above), so the hierarchy is
  // a forest exactly when a walk down from the parentless nodes visits
  // every node; one not reached is on a cycle. Linear, without recursion.
  static void checkForest(const Model& m) {
    std::vector<bool> seen(m.nodes.size(), false);
    std::vector<int> stack;
    for (std::size_t i = 0; i < m.nodes.size(); ++i)
      if (m.nodes[i].parent < 0) stack.push_back(int(i));
    while (!stack.empty()) {
      const int n = stack.back();
      stack.pop_back();
      seen[std::size_t(n)] = true;
      for (int c : m.nodes[std::size_t(n)].children) stack.push_back(c);
    }
    for (std::size_t i = 0; i < m.nodes.size(); ++i)
      if (!seen[i]) fail(idx("/nodes", i), "node hierarchy has a cycle");
  }

  // The parentless nodes, restricted to the scene's when the file has a scene.
  void chooseRoots(Model& m) const {
    for (std::size_t i = 0; i < m.nodes.size(); ++i)
      if (m.nodes[i].parent < 0) m.roots.push_back(int(i));
    const int scene = g_.defaultScene >= 0 ? g_.defaultScene : (g_.scenes.empty() ? -1 : 0);
    if (scene < 0 || std::size_t(scene) >= g_.scenes.size() || g_.scenes[std::size_t(scene)].nodes.empty()) return;
    std::vector<int> roots;
    for (int r : g_.scenes[std::size_t(scene)].nodes)
      if (r >= 0 && std::size_t(r) < m.nodes.size() && m.nodes[std::size_t(r)].parent < 0 &&
          std::find(roots.begin(), roots.end(), r) == roots.end())
        roots.push_back(r);
    if (!roots.empty()) m.roots = roots;
  }

  // Meshes no node shows (a bare mesh file) get a node of their own.
  static void addBareMeshNodes(Model& m) {
    bool anyShown = false;
    for (const int r : m.roots) anyShown = anyShown || reaches(m, r);
    if (anyShown) return;
    for (std::size_t k = 0; k < m.meshes.size(); ++k) {
      Node n;
      n.name = m.meshes[k].name;
      n.mesh = int(k);
      m.nodes.push_back(n);
      m.roots.push_back(int(m.nodes.size() - 1));
    }
  }

  // Whether the tree under `n` shows a mesh (iterative: chains are 65,536 deep).
  static bool reaches(const Model& m, int n) {
    std::vector<int> stack{n};
    while (!stack.empty()) {
      const Node& node = m.nodes[std::size_t(stack.back())];
      stack.pop_back();
      if (node.mesh >= 0) return true;
      stack.insert(stack.end(), node.children.begin(), node.children.end());
    }
    return false;
  }

  const tg::Model& g_;
  const LoadLimits& limits_;
};

std::uint32_t le32(const std::uint8_t* p) {
  return std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 | std::uint32_t(p[3]) << 24;
}

// Checks the GLB container before tinygltf sees it.
std::string checkGlb(const std::vector<std::uint8_t>& b) {
  if (b.size() < 20) return "truncated GLB: " + std::to_string(b.size()) + " bytes, the header needs 20";
  const std::uint32_t version = le32(&b[4]), length = le32(&b[8]);
  if (version != 2) return "GLB version " + std::to_string(version) + " (only glTF 2.0 is supported)";
  if (length > b.size())
    return "truncated GLB: header says " + std::to_string(length) + " bytes, the file has " + std::to_string(b.size());
  if (length < 20) return "GLB header: length " + std::to_string(length) + " is too small";
  std::uint64_t at = 12;
  bool first = true;
  while (at + 8 <= length) {
    const std::uint32_t clen = le32(&b[at]), ctype = le32(&b[at + 4]);
    if (at + 8 + std::uint64_t(clen) > length)
      return "truncated GLB: chunk at byte " + std::to_string(at) + " claims " + std::to_string(clen) +
             " bytes past the end";
    if (first && ctype != 0x4E4F534Au) return "GLB: first chunk (byte 12) is not JSON";
    first = false;
    at += 8 + std::uint64_t(clen);
  }
  if (first) return "GLB has no JSON chunk";
  return {};
}

}  // namespace

std::variant<Model, std::string> loadModelFromMemory(const std::vector<std::uint8_t>& bytes, const std::string& name,
                                                     const std::string& baseDir, const LoadLimits& limits) {
  tg::TinyGLTF loader;
  ImageLoaderContext ctx{limits.maxTextureSize};
  loader.SetImageLoader(&loadImage, &ctx);
  FileAccess access{limits.maxFileBytes};
  loader.SetFsCallbacks(tg::FsCallbacks{&fileExists, &expandPath, &readWholeFile, &refuseWrite, &access});
  tg::Model g;
  std::string err, warn;
  bool ok = false;
  const bool glb = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
  if (glb) {
    const std::string e = checkGlb(bytes);
    if (!e.empty()) return name + ": " + e;
    // tinygltf recurses into nested JSON: check the depth before it sees the text.
    const std::string_view json(reinterpret_cast<const char*>(bytes.data()) + 20, le32(&bytes[12]));
    if (auto deep = core::jsonDepthError(json, limits.maxJsonDepth); !deep.empty()) return name + ": JSON chunk: " + deep;
    ok = loader.LoadBinaryFromMemory(&g, &err, &warn, bytes.data(), unsigned(bytes.size()), baseDir);
  } else {
    std::size_t first = 0;
    while (first < bytes.size() && std::isspace(bytes[first])) ++first;
    if (first == bytes.size() || bytes[first] != '{')
      return name + ": not a glTF file (neither a GLB header nor a JSON object)";
    const std::string text(bytes.begin(), bytes.end());
    if (auto deep = core::jsonDepthError(text, limits.maxJsonDepth); !deep.empty()) return name + ": " + deep;
    ok = loader.LoadASCIIFromString(&g, &err, &warn, text.c_str(), unsigned(text.size()), baseDir);
  }
  if (!ok) {
    while (!err.empty() && (err.back() == '\n' || err.back() == ' ')) err.pop_back();
    for (auto& c : err)
      if (c == '\n') c = ';';
    return name + ": not valid glTF 2.0: " + (err.empty() ? "parse failed" : core::printable(err, 400));
  }
  try {
    Model m = Converter(g, limits).run();
    m.source = name;
    return m;
  } catch (const core::ParseError& e) {
    return name + ": " + e.what();
  } catch (const std::bad_alloc&) {
    return name + ": out of memory while loading";
  } catch (const std::exception& e) {
    return name + ": " + e.what();
  }
}

std::variant<Model, std::string> loadModel(const std::string& path, const LoadLimits& limits) {
  std::string error;
  auto text = core::readInputFile(path, limits.maxFileBytes, "a glTF model", &error);
  if (!text) return error;
  const std::vector<std::uint8_t> bytes(text->begin(), text->end());
  text.reset();
  std::string base = std::filesystem::path(path).parent_path().string();
  if (base.empty()) base = ".";
  return loadModelFromMemory(bytes, path, base, limits);
}

}  // namespace facsrig::model
