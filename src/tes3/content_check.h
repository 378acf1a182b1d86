// What a load order's cells need and whether it is there: the content
// doctor behind `lx check`. For every cell, its references and lights, the
// IDs no loaded plugin defines, every model the resolved references name
// (present, parsed, or why not) and every texture those models name (drawn
// or not), resolved as the game resolves them. Nothing is built into a
// scene; each model is read once (ModelLibrary), on several threads.
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "tes3/models.h"
#include "tes3/world.h"

namespace lx::tes3 {

struct ModelCheck {
  std::string path;  // normalised VFS path: "meshes\oaab\d\x.nif"
  bool present = false;
  std::string error;  // set when present but unreadable (the parser's message, with file and offset)
  size_t references = 0;
  bool ok() const { return present && error.empty(); }
};

struct TextureCheck {
  std::string name;                     // normalised as the models write it
  std::optional<std::string> resolved;  // the VFS path it resolves to
  size_t models = 0;                    // how many of the cell's models name it
};

// A texture the cell's terrain (LAND VTEX) uses. An index that its file's
// LTEX records do not define is drawn with the default texture, as OpenMW
// does, and reported.
struct TerrainTextureCheck {
  uint16_t index = 0;                   // VTEX value; 0 is the default texture
  std::string name;                     // the LTEX file name (or the default's)
  std::optional<std::string> resolved;  // the VFS path it resolves to
  size_t tiles = 0;                     // of the 256
  bool unknown_index = false;           // no LTEX defines it
};

struct CellCheck {
  std::string label;
  bool interior = true;
  size_t references = 0;  // live references after the merge
  size_t resolved = 0;    // whose ID names a loaded placeable record
  size_t lights = 0;      // of those, LIGH
  size_t lights_without_model = 0;
  std::map<std::string, size_t> unresolved_ids;  // lower-case ID -> references
  std::vector<ModelCheck> models;                // by path
  std::vector<TextureCheck> textures;            // by name
  bool land = false;                             // exteriors: a LAND record with textures
  std::vector<TerrainTextureCheck> terrain;      // by VTEX index

  size_t models_missing() const;
  size_t models_broken() const;
  size_t textures_missing() const;
  size_t terrain_problems() const;  // unknown indices and unresolved files
  bool clean() const {
    return unresolved_ids.empty() && !models_missing() && !models_broken() && !textures_missing() &&
           !terrain_problems();
  }
};

struct ContentCheck {
  std::vector<CellCheck> cells;
  std::vector<std::string> errors;    // plugins and archives that could not be read, bad records
  std::vector<std::string> warnings;  // missing masters, stale master sizes, ...
  std::vector<std::pair<std::string, std::string>> missing_masters;  // (plugin, master)
  size_t models_read = 0;             // distinct models parsed
  // Nothing missing or broken: no error, no missing master, every cell clean.
  // Other warnings (a master's size changed) do not count.
  bool clean() const;
};

struct CheckOptions {
  unsigned threads = 0;  // 0: the hardware's count
  // Called from the reading threads as models are read (done, total).
  std::function<void(size_t, size_t)> on_model;
};

// Checks `cells` (every cell of the world when empty).
ContentCheck check_content(const World& world, const vfs::Vfs& vfs, ModelLibrary& models,
                           std::vector<const MergedCell*> cells = {}, const CheckOptions& options = {});

}  // namespace lx::tes3
