#include "formats/nif/file.h"

#include <fmt/format.h>

#include "core/byte_writer.h"
#include "core/error.h"
#include "core/strings.h"
#include "formats/nif/blocks.h"
#include "formats/nif/stream.h"

namespace lx::nif {

namespace {

// Type names are short identifiers; a long one means we are reading
// garbage (or a version whose blocks are not laid out like this).
constexpr uint32_t kMaxTypeName = 128;
// The header line is about 40 bytes; look no further for its newline.
constexpr size_t kMaxHeaderLine = 128;

// Reads the header line and version, refusing anything but 4.0.0.2 with a
// message that names the version found.
void read_header(ByteReader& r) {
  Bytes head = r.data().first(std::min(r.size(), kMaxHeaderLine));
  size_t nl = 0;
  while (nl < head.size() && head[nl] != '\n') ++nl;
  if (nl == head.size()) throw FormatError("not a NIF file: no header line", 0);
  std::string_view line = r.chars(nl);
  r.skip(1);
  std::optional<uint32_t> version;
  if (r.remaining() >= 4) version = r.u32();

  if (line == File::kHeaderLine && version == File::kVersion) return;
  for (std::string_view prefix : {"NetImmerse File Format, Version ", "Gamebryo File Format, Version "}) {
    if (line.starts_with(prefix)) {
      std::string found = printable(line.substr(prefix.size()));
      if (found == "4.0.0.2")
        throw FormatError(version ? fmt::format("header line says 4.0.0.2 but the version field is {} (0x{:08X})",
                                                version_string(*version), *version)
                                  : std::string("header line says 4.0.0.2 but the version field is missing"),
                          nl + 1);
      throw FormatError(fmt::format("NIF version {} is not supported (lxengine reads NetImmerse 4.0.0.2)", found), 0);
    }
  }
  throw FormatError(
      version ? fmt::format("not a NetImmerse 4.0.0.2 file: header line '{}', version field {} (0x{:08X})",
                            printable(line), version_string(*version), *version)
              : fmt::format("not a NetImmerse 4.0.0.2 file: header line '{}'", printable(line)),
      0);
}

std::string_view read_type_name(ByteReader& r) {
  uint64_t at = r.file_offset();
  uint32_t n = r.u32();
  if (n == 0 || n > kMaxTypeName)
    throw FormatError(fmt::format("block type name of {} bytes (expected 1 to {})", n, kMaxTypeName), at);
  return r.chars(r.require_count(n, 1, "block type name"));
}

}  // namespace

std::string version_string(uint32_t v) {
  return fmt::format("{}.{}.{}.{}", v >> 24, (v >> 16) & 0xFF, (v >> 8) & 0xFF, v & 0xFF);
}

std::string File::describe(size_t index) const {
  return index < blocks.size() ? fmt::format("block {} {}", index, blocks[index]->type())
                               : fmt::format("block {}", index);
}

File File::read(Bytes data) {
  File f;
  ByteReader r(data);
  read_header(r);
  uint32_t count = r.u32();
  // The smallest block is a 1-character type name with no fields.
  r.require_count(count, 5, "block count");
  f.blocks.reserve(count);
  f.spans.reserve(count);
  NifIn in(r);
  for (uint32_t i = 0; i < count; ++i) {
    uint64_t start = r.file_offset();
    with_context(fmt::format("block {}", i), start, [&] {
      std::string_view type = read_type_name(r);
      std::unique_ptr<Block> b = make_block(type);
      if (!b) throw FormatError(fmt::format("unknown block type '{}'", printable(type)), start);
      with_context(b->type(), std::nullopt, [&] { b->read(in); });
      f.blocks.push_back(std::move(b));
    });
    f.spans.push_back({start, r.file_offset()});
  }
  with_context("footer", r.file_offset(), [&] {
    uint32_t n = r.u32();
    r.require_count(n, 4, "roots");
    f.roots.resize(n);
    for (int32_t& root : f.roots) root = r.i32();
  });
  Bytes rest = r.rest();
  f.trailing.assign(rest.begin(), rest.end());
  f.check_links();
  return f;
}

std::vector<uint8_t> File::write() const {
  check_links();
  std::vector<uint8_t> out;
  // A guess at the size saves a few regrowths (and keeps GCC 12 from a
  // false -Wstringop-overflow on the first insert into an empty vector).
  out.reserve(64 + 128 * blocks.size());
  ByteWriter w(out);
  w.chars(kHeaderLine);
  w.u8('\n');
  w.u32(kVersion);
  w.u32(NifOut::fit<uint32_t>(blocks.size(), "block list"));
  NifOut o(w);
  for (size_t i = 0; i < blocks.size(); ++i) {
    with_context(describe(i), std::nullopt, [&] {
      std::string_view type = blocks[i]->type();
      w.u32(static_cast<uint32_t>(type.size()));
      w.chars(type);
      blocks[i]->write(o);
    });
  }
  w.u32(NifOut::fit<uint32_t>(roots.size(), "root list"));
  for (int32_t root : roots) w.i32(root);
  w.bytes(trailing);
  return out;
}

void File::check_links() const {
  auto where = [&](size_t i) -> std::optional<uint64_t> {
    if (i < spans.size()) return spans[i].offset;
    return std::nullopt;
  };
  for (size_t i = 0; i < blocks.size(); ++i)
    if (!blocks[i]) throw FormatError(fmt::format("block {} is empty", i));

  LinkCheck check(blocks);
  for (size_t i = 0; i < blocks.size(); ++i) {
    check.begin(i);
    with_context(describe(i), where(i), [&] { blocks[i]->check_links(check); });
  }
  for (size_t k = 0; k < roots.size(); ++k)
    if (roots[k] < -1 || roots[k] >= static_cast<int64_t>(blocks.size()))
      throw FormatError(fmt::format("footer: root {} is block {}, out of range ({} blocks)", k, roots[k], blocks.size()));

  // A cycle through down links would send any walk of the graph round
  // forever; look for one with an iterative depth-first search.
  const auto& down = check.down_links();
  enum : uint8_t { kNew, kOpen, kDone };
  std::vector<uint8_t> state(blocks.size(), kNew);
  std::vector<std::pair<size_t, size_t>> stack;  // block, next link to follow
  for (size_t start = 0; start < blocks.size(); ++start) {
    if (state[start] != kNew) continue;
    stack.push_back({start, 0});
    state[start] = kOpen;
    while (!stack.empty()) {
      auto& [b, next] = stack.back();
      if (next == down[b].size()) {
        state[b] = kDone;
        stack.pop_back();
        continue;
      }
      size_t to = static_cast<size_t>(down[b][next++]);
      if (state[to] == kOpen) {
        std::string path;
        size_t k = 0;
        while (k < stack.size() && stack[k].first != to) ++k;
        for (; k < stack.size(); ++k) path += describe(stack[k].first) + " -> ";
        path += describe(to);
        throw FormatError("links form a cycle: " + path, where(to));
      }
      if (state[to] == kNew) {
        state[to] = kOpen;
        stack.push_back({to, 0});
      }
    }
  }

  // The node tree's height, over child links only (the graph is acyclic
  // now, so heights are well defined): postorder with memoised heights.
  std::vector<size_t> height(blocks.size(), 0);
  std::vector<uint8_t> done(blocks.size(), 0);
  for (size_t start = 0; start < blocks.size(); ++start) {
    if (done[start]) continue;
    stack.clear();
    stack.push_back({start, 0});
    while (!stack.empty()) {
      auto& [b, next] = stack.back();
      const auto* node = dynamic_cast<const NiNode*>(blocks[b].get());
      size_t n = node ? node->children.size() : 0;
      if (next == n) {
        size_t h = 1;
        for (size_t k = 0; k < n; ++k) {
          int32_t c = node->children[k].index;
          if (c >= 0) h = std::max(h, height[static_cast<size_t>(c)] + 1);
        }
        if (h > kMaxNodeDepth)
          throw FormatError(fmt::format("node tree deeper than {} levels", kMaxNodeDepth), where(b));
        height[b] = h;
        done[b] = 1;
        stack.pop_back();
        continue;
      }
      int32_t c = node->children[next++].index;
      if (c >= 0 && !done[static_cast<size_t>(c)]) stack.push_back({static_cast<size_t>(c), 0});
    }
  }
}

}  // namespace lx::nif
