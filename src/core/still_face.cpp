#include "core/still_face.hpp"

#include "core/au_catalog.hpp"

namespace facsrig::core {

FaceState stillFace(std::span<const AuValue> values) {
  FaceState f;
  const std::size_t n = channelCount();
  f.target.assign(n, 0.0);
  f.current.assign(n, 0.0);
  f.output.assign(n, 0.0);
  for (const AuValue& v : values) f.target[v.channel] = f.current[v.channel] = f.output[v.channel] = v.value;
  return f;
}

}  // namespace facsrig::core
