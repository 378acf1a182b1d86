// lxengine's own sample data set: a complete Data Files folder (a master, a
// patch plugin, an archive of models and textures, an openmw.cfg) made from
// code with lxengine's own writers, so that the demo and the tests need
// nothing from outside.
//
//   sample::Generated g = sample::generate();        // in memory
//   sample::Manifest m = sample::write_sample("out"); // into a folder
//   const sample::CellManifest* hall = m.cell(sample::kHallName);
//
// Generation is deterministic: the same bytes on every run. The Manifest
// describes what was made (files, record counts, per-cell reference and
// light counts before and after the patch, the patch's exact effects,
// every model and texture): tests read expected counts from it, so that no
// count is written down twice.
//
// What the patch (lxsample_patch.esp, master lxsample.esm) does:
//  * LIGH kPatchRecolouredLight: recoloured (green becomes amber), radius kept;
//  * STAT kPatchRemodelledStatic: its model becomes kPatchStatueModel;
//  * LIGH kPatchNewLight: a new record (teal, radius 320);
//  * CELL kHallName (header fields repeated unchanged):
//    - deletes two of the master's references (DELE; master index 1): one
//      crate and one wall torch;
//    - replaces one (same RefNum, no DELE): the rug, turned and moved;
//    - adds three of its own (master index 0, numbered from 1): a barrel, a
//      crate and one kPatchNewLight.
//  So the hall has kHallRefs references and kHallLights lights in the master
//  alone, and kHallRefs + 1 references and still kHallLights lights (one
//  torch fewer, one teal light more) with the patch loaded.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "formats/esm/fourcc.h"

namespace lx::sample {

// Files.
inline constexpr std::string_view kEsmName = "lxsample.esm";
inline constexpr std::string_view kPatchName = "lxsample_patch.esp";
inline constexpr std::string_view kBsaName = "lxsample.bsa";
inline constexpr std::string_view kConfigName = "openmw.cfg";
// HEDR author of both plugins; also how write_sample recognises its own files.
inline constexpr std::string_view kAuthor = "lxengine sample";
// The first line of the openmw.cfg written (recognised the same way).
inline constexpr std::string_view kConfigMarker = "# lxengine sample data (written by lx sample)";

// Interiors.
inline constexpr std::string_view kHallName = "Lx Sample Hall";
inline constexpr size_t kHallLights = 17;  // more than an 8-slot shader can take
inline constexpr size_t kHallRefs = 150;
inline constexpr float kHallSizeX = 2048, kHallSizeY = 1536, kHallWallHeight = 512;  // centred on the origin
inline constexpr std::string_view kCellarName = "Lx Sample Cellar";
inline constexpr size_t kCellarLights = 3;

// The exterior: cells kExteriorMin..kExteriorMax on both axes, each with LAND.
inline constexpr int kExteriorMin = -1, kExteriorMax = 1;
inline constexpr size_t kExteriorCells = 9;
inline constexpr std::string_view kRegionId = "lx_sample_coast";
inline constexpr std::string_view kRegionName = "Lx Sample Coast";

// What the patch changes (see the top of this file).
inline constexpr std::string_view kPatchRecolouredLight = "lx_light_green";
inline constexpr std::string_view kPatchRemodelledStatic = "lx_statue";
inline constexpr std::string_view kPatchStatueModel = "lx\\statue_gilded.nif";
inline constexpr std::string_view kPatchNewLight = "lx_light_teal";

struct FileManifest {
  std::string name;  // file name inside the output folder
  uint64_t size = 0;
};

struct CellManifest {
  std::string name;  // the interior's ID; "" for exteriors
  bool interior = false;
  int grid_x = 0, grid_y = 0;  // exteriors
  bool has_land = false;
  // References and LIGH references as written in lxsample.esm ...
  size_t refs = 0;
  size_t lights = 0;
  // ... of which lights that are on (not kOffByDefault).
  size_t lights_on = 0;
  // ... and with lxsample_patch.esp loaded on top.
  size_t refs_after_patch = 0;
  size_t lights_after_patch = 0;
};

// A reference the patch touches. `index` is the RefNum index; `master` is as
// the patch's FRMR writes it (1: lxsample.esm, 0: the patch's own).
struct RefEffect {
  std::string cell;
  uint32_t index = 0;
  uint8_t master = 0;
  std::string id;  // base object
};

struct PatchManifest {
  std::vector<std::pair<esm::FourCC, std::string>> overridden;  // records of the master replaced
  std::vector<std::pair<esm::FourCC, std::string>> added;       // new records
  std::vector<RefEffect> deleted_refs, replaced_refs, added_refs;
};

struct Manifest {
  std::vector<FileManifest> files;
  std::map<esm::FourCC, size_t> esm_records;    // per type, the TES3 header not counted
  std::map<esm::FourCC, size_t> patch_records;  // likewise
  std::vector<CellManifest> cells;              // interiors, then exteriors by (x, y)
  std::vector<std::string> models;    // archive paths ("meshes\lx\wall.nif"), sorted
  std::vector<std::string> textures;  // archive paths ("textures\lx\stone.dds"), sorted
  PatchManifest patch;
  double seconds = 0;  // generation time (not part of the data)

  const CellManifest* cell(std::string_view interior_name) const;
  const CellManifest* exterior(int x, int y) const;
  const FileManifest* file(std::string_view name) const;
};

struct GeneratedFile {
  std::string name;
  std::vector<uint8_t> bytes;
};

struct Generated {
  // lxsample.esm, lxsample_patch.esp, lxsample.bsa (the openmw.cfg names a
  // folder, so write_sample makes it).
  std::vector<GeneratedFile> files;
  Manifest manifest;
  const GeneratedFile* file(std::string_view name) const;
};

Generated generate();

// openmw.cfg for the sample in `data_dir`: the marker line, data="..." (with
// OpenMW's & quoting), fallback-archive and the two content lines.
std::string openmw_cfg(const std::filesystem::path& data_dir);

struct WriteOptions {
  // Overwrite files of the sample's names that are not sample files.
  bool force = false;
};

// Generates and writes the four files into `dir` (created when missing),
// every path made with safe_join. Throws RefusedError, before writing
// anything, when a file of one of those names exists there and is not one
// of the sample's own (a plugin by kAuthor, an archive holding only
// meshes\lx\ and textures\lx\ entries, a cfg starting with kConfigMarker),
// unless options.force. The manifest's files include openmw.cfg.
Manifest write_sample(const std::filesystem::path& dir, const WriteOptions& options = {});
// Makes sure `dir` holds the current sample: generates it and writes the
// files only when one is missing or differs from what was generated (so a
// folder already up to date is left untouched). Refuses foreign files as
// write_sample does without force.
Manifest ensure_sample(const std::filesystem::path& dir);
// write_sample for data generated already.
Manifest write_generated(const Generated& generated, const std::filesystem::path& dir,
                         const WriteOptions& options = {});

}  // namespace lx::sample
