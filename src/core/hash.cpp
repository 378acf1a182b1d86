#include "core/hash.h"

#include <new>

#include <fmt/format.h>
#include <xxhash.h>

namespace lx {

Hasher::Hasher() : state_(XXH3_createState()) {
  if (!state_) throw std::bad_alloc();
  XXH3_64bits_reset(static_cast<XXH3_state_t*>(state_));
}

Hasher::~Hasher() { XXH3_freeState(static_cast<XXH3_state_t*>(state_)); }

Hasher& Hasher::bytes(std::span<const uint8_t> b) {
  XXH3_64bits_update(static_cast<XXH3_state_t*>(state_), b.data(), b.size());
  return *this;
}

Hasher& Hasher::text(std::string_view s) {
  value(static_cast<uint64_t>(s.size()));
  return bytes({reinterpret_cast<const uint8_t*>(s.data()), s.size()});
}

uint64_t Hasher::digest() const { return XXH3_64bits_digest(static_cast<XXH3_state_t*>(state_)); }
std::string Hasher::hex() const { return hash_hex(digest()); }

uint64_t hash_bytes(std::span<const uint8_t> b) { return XXH3_64bits(b.data(), b.size()); }
std::string hash_hex(uint64_t h) { return fmt::format("{:016x}", h); }

}  // namespace lx
