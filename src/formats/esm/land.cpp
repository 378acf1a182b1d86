#include "formats/esm/land.h"

#include <algorithm>
#include <cmath>

namespace lx::esm {

std::array<float, kLandVertices> LandHeights::decode() const {
  std::array<float, kLandVertices> h;
  float row = offset;
  for (int y = 0; y < kLandSide; ++y) {
    row += deltas[y * kLandSide];
    float col = row;
    h[y * kLandSide] = row * kLandHeightScale;
    for (int x = 1; x < kLandSide; ++x) {
      col += deltas[y * kLandSide + x];
      h[y * kLandSide + x] = col * kLandHeightScale;
    }
  }
  return h;
}

namespace {

// The step from `from` toward `target`, as an i8. The running value is kept
// in float exactly as decode() accumulates it, so decoding reproduces it.
int8_t step(float target, float from) {
  double d = std::nearbyint(static_cast<double>(target) - static_cast<double>(from));
  if (!(d >= -128)) d = -128;  // also catches NaN
  if (d > 127) d = 127;
  return static_cast<int8_t>(d);
}

}  // namespace

LandHeights LandHeights::encode(std::span<const float, kLandVertices> world) {
  return encode(world, world[0] / kLandHeightScale);
}

LandHeights LandHeights::encode(std::span<const float, kLandVertices> world, float offset) {
  LandHeights out;
  out.offset = offset;
  float row = offset;
  for (int y = 0; y < kLandSide; ++y) {
    int8_t d = step(world[y * kLandSide] / kLandHeightScale, row);
    out.deltas[y * kLandSide] = d;
    row += d;
    float col = row;
    for (int x = 1; x < kLandSide; ++x) {
      int8_t dx = step(world[y * kLandSide + x] / kLandHeightScale, col);
      out.deltas[y * kLandSide + x] = dx;
      col += dx;
    }
  }
  return out;
}

// Stored value k lies at tile (x1 * 4 + x2, y1 * 4 + y2) with
// k = ((y1 * 4 + x1) * 4 + y2) * 4 + x2: sixteen 4x4 blocks, block-major.
static size_t vtex_grid_index(size_t k) {
  size_t x2 = k & 3, y2 = (k >> 2) & 3, x1 = (k >> 4) & 3, y1 = (k >> 6) & 3;
  return (y1 * 4 + y2) * kLandTextureSide + (x1 * 4 + x2);
}

std::array<uint16_t, kLandTextures> vtex_to_grid(std::span<const uint16_t, kLandTextures> stored) {
  std::array<uint16_t, kLandTextures> grid;
  for (size_t k = 0; k < kLandTextures; ++k) grid[vtex_grid_index(k)] = stored[k];
  return grid;
}

std::array<uint16_t, kLandTextures> grid_to_vtex(std::span<const uint16_t, kLandTextures> grid) {
  std::array<uint16_t, kLandTextures> stored;
  for (size_t k = 0; k < kLandTextures; ++k) stored[k] = grid[vtex_grid_index(k)];
  return stored;
}

std::array<int8_t, 81> world_map_heights(std::span<const float, kLandVertices> world) {
  std::array<int8_t, 81> out;
  for (int row = 0; row < 9; ++row) {
    for (int col = 0; col < 9; ++col) {
      int vy = row * (kLandSide - 1) / 9, vx = col * (kLandSide - 1) / 9;
      float h = world[vy * kLandSide + vx];
      h = h > 0 ? h / 128.0f : h / 16.0f;
      out[row * 9 + col] = static_cast<int8_t>(std::clamp(h, -128.0f, 127.0f));
    }
  }
  return out;
}

namespace {

template <class T>
std::vector<T> read_array(const Subrecord& s, size_t n, std::string_view what) {
  ByteReader r = s.reader();
  r.require(n * sizeof(T), what);
  std::vector<T> out;
  r.array<T>(n, out);
  return out;
}

}  // namespace

Land Land::load(const RecordView& r) {
  Land l;
  l.record_flags = r.flags();
  for_each_subrecord(r, [&](const Subrecord& s) {
    switch (s.tag.value) {
      case FourCC("INTV").value: {
        ByteReader b = s.reader();
        l.grid_x = b.i32();
        l.grid_y = b.i32();
        break;
      }
      case FourCC("DATA").value: l.flags = s.get<uint32_t>(); break;
      case FourCC("DELE").value: l.deleted = true; break;
      case FourCC("VNML").value: l.normals = read_array<int8_t>(s, kLandVertices * 3, "VNML"); break;
      case FourCC("VCLR").value: l.colors = read_array<uint8_t>(s, kLandVertices * 3, "VCLR"); break;
      case FourCC("WNAM").value: l.world_map = read_array<int8_t>(s, 81, "WNAM"); break;
      case FourCC("VHGT").value: {
        ByteReader b = s.reader();
        b.require(4 + kLandVertices, "VHGT");
        LandHeights h;
        h.offset = b.f32();
        std::memcpy(h.deltas.data(), b.bytes(kLandVertices).data(), kLandVertices);
        // Some writers drop the 3 padding bytes.
        for (size_t i = 0; i < h.padding.size() && !b.at_end(); ++i) h.padding[i] = b.u8();
        l.heights = h;
        break;
      }
      case FourCC("VTEX").value: {
        ByteReader b = s.reader();
        b.require(kLandTextures * 2, "VTEX");
        std::array<uint16_t, kLandTextures> stored;
        for (uint16_t& v : stored) v = b.u16();
        l.textures = vtex_to_grid(stored);
        break;
      }
      default: break;
    }
  });
  return l;
}

void Land::save(RecordWriter& w) const {
  w.begin(kType, record_flags);
  w.begin_sub("INTV");
  w.bytes().i32(grid_x);
  w.bytes().i32(grid_y);
  w.end_sub();
  if (deleted) w.u32("DELE", 0);
  w.u32("DATA", flags);
  if (!normals.empty()) w.raw("VNML", Bytes(reinterpret_cast<const uint8_t*>(normals.data()), normals.size()));
  if (heights) {
    w.begin_sub("VHGT");
    w.bytes().f32(heights->offset);
    w.bytes().bytes(Bytes(reinterpret_cast<const uint8_t*>(heights->deltas.data()), kLandVertices));
    w.bytes().bytes(heights->padding);
    w.end_sub();
  }
  if (!world_map.empty())
    w.raw("WNAM", Bytes(reinterpret_cast<const uint8_t*>(world_map.data()), world_map.size()));
  if (!colors.empty()) w.raw("VCLR", colors);
  if (textures) {
    std::array<uint16_t, kLandTextures> stored = grid_to_vtex(*textures);
    w.begin_sub("VTEX");
    for (uint16_t v : stored) w.bytes().u16(v);
    w.end_sub();
  }
  w.end();
}

}  // namespace lx::esm
