// DDS writing: DXT1 / DXT5 through libsquish, or uncompressed BGRA8 with
// masks (A8R8G8B8, the layout every DDS reader knows). The project's sample
// textures are made with this.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "formats/image/image.h"

namespace lx::image {

enum class DdsWriteFormat : uint8_t { Dxt1, Dxt5, Bgra8 };

// libsquish's colour fitters: fast = range fit, normal = cluster fit,
// best = iterative cluster fit (several times slower than cluster fit).
enum class DxtQuality : uint8_t { Fast, Normal, Best };

struct DdsWriteOptions {
  DdsWriteFormat format = DdsWriteFormat::Dxt5;
  DxtQuality quality = DxtQuality::Normal;
};

// Writes `chain` as it is: level i must be max(1, w >> i) x max(1, h >> i)
// of the top (throws lx::Error otherwise). DXT1 keeps texels with alpha
// below 128 transparent (3-colour blocks).
std::vector<uint8_t> write_dds(const MipChain& chain, const DdsWriteOptions& options);

// One image, with a full gamma-correct mip chain when `mips` is set.
std::vector<uint8_t> write_dds(const Image& image, const DdsWriteOptions& options, bool mips);

// "dxt1" / "dxt5" / "rgba" (also "bgra8"); "fast" / "normal" / "best".
std::optional<DdsWriteFormat> parse_dds_write_format(std::string_view s);
std::optional<DxtQuality> parse_dxt_quality(std::string_view s);

}  // namespace lx::image
