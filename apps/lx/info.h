// `lx info`: each format contributes one summary function. The format is told
// from the bytes, never from the extension.
#pragma once

#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "core/byte_reader.h"

namespace lx::cli {

// "esm", "bsa", "nif", "dds", "tga", "bmp", "png", or "" when unknown.
std::string detect_format(Bytes head);

// Each returns a JSON object with at least "format"; it throws lx::Error on
// bad bytes. `name` is the file's path, for messages.
nlohmann::json info_esm(Bytes bytes, const std::string& name);
nlohmann::json info_bsa(Bytes bytes, const std::string& name);
nlohmann::json info_nif(Bytes bytes, const std::string& name);
// DDS, TGA, BMP and PNG.
nlohmann::json info_image(Bytes bytes, const std::string& name, std::string_view format);

}  // namespace lx::cli
