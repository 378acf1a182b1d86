// The bridge from texture files to renderers: a scene::TextureDecoder built
// on formats/image, and TextureHandles whose acquire callback opens a path
// in the VFS. Like OpenMW's nifosg, this is the one place that knows both
// the codecs and the scene's renderer-neutral types.
#pragma once

#include <string>

#include "scene/scene.h"
#include "scene/texture_data.h"

namespace lx::vfs {
class Vfs;
}

namespace lx::tes3 {

// DDS with DXT1/3/5 and keep_compressed: the header is read first and then
// each level straight from the stream into its buffer, so the file is never
// held whole. Everything else decodes to RGBA8 (DDS mips kept; TGA/BMP/PNG
// one level). Errors name the texture.
scene::TextureData decode_texture(const scene::TextureHandle& handle, bool keep_compressed);
scene::TextureDecoder texture_decoder();

// A handle for a VFS path ("textures\tx_wood.dds"); the Vfs must outlive it.
scene::TextureHandle vfs_texture(const vfs::Vfs& vfs, const std::string& path);

scene::TextureFormat format_from_name(std::string_view path);

}  // namespace lx::tes3
