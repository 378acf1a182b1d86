#include "trace/sampler.h"

namespace lx::trace {

PixelSampler::Pair PixelSampler::pair(uint32_t id) const {
  Pair p;
  uint64_t h = hash_combine(base_, id);
  p.seq_ = seq_;
  p.random_ = h;
  p.shuffle_ = static_cast<uint32_t>(h);
  p.sx_ = static_cast<uint32_t>(h >> 32);
  p.sy_ = static_cast<uint32_t>(mix64(h) >> 32);
  return p;
}

glm::vec2 PixelSampler::get2d(uint32_t id, uint32_t index) const { return pair(id)(index); }

}  // namespace lx::trace
