// A NIF 4.0.0.2 file: the blocks in file order and the footer's roots.
//
// Layout: the header line "NetImmerse File Format, Version 4.0.0.2\n", u32
// version 0x04000002, u32 block count; then each block as its type name
// (u32 length + chars) followed by its fields; then u32 root count and the
// root indices. Blocks carry no sizes, so an unknown type ends the read.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/byte_reader.h"
#include "formats/nif/block.h"

namespace lx::nif {

// Where a block was found: `offset` is the first byte of its type name,
// `end` one past its last byte.
struct BlockSpan {
  uint64_t offset = 0, end = 0;
};

class File {
 public:
  static constexpr uint32_t kVersion = 0x04000002;
  static constexpr std::string_view kHeaderLine = "NetImmerse File Format, Version 4.0.0.2";
  // Scene graphs deeper than this are refused, so that code walking the
  // tree recursively cannot run out of stack (real models stay under 40).
  static constexpr size_t kMaxNodeDepth = 256;

  std::vector<std::unique_ptr<Block>> blocks;
  std::vector<int32_t> roots;
  // Filled by read(): one per block. Empty for a file built in code.
  std::vector<BlockSpan> spans;
  // Bytes after the footer, kept so that the file writes back unchanged.
  std::vector<uint8_t> trailing;

  // Parses and checks the links (check_links()); throws FormatError naming
  // the offset, and the block index and type when a block is at fault.
  static File read(Bytes data);
  std::vector<uint8_t> write() const;

  // Every link in range (or -1) and naming a block of the class its field
  // expects; no cycle through down links; roots in range; the node tree
  // no deeper than kMaxNodeDepth.
  void check_links() const;

  size_t size() const { return blocks.size(); }
  const Block* block(int32_t index) const {
    return index >= 0 && static_cast<size_t>(index) < blocks.size() ? blocks[static_cast<size_t>(index)].get() : nullptr;
  }
  // The block a link names, or nullptr when it is -1, out of range or of
  // another class.
  template <class T, template <class> class L>
  const T* get(L<T> link) const {
    return dynamic_cast<const T*>(block(link.index));
  }
  template <class T, template <class> class L>
  T* get_mut(L<T> link) {
    return const_cast<T*>(get(link));
  }
  // Every block of class T, in file order.
  template <class T>
  std::vector<const T*> all() const {
    std::vector<const T*> out;
    for (const auto& b : blocks)
      if (auto* t = dynamic_cast<const T*>(b.get())) out.push_back(t);
    return out;
  }

  // Appends a block and returns its link (for files built in code).
  template <class T>
  Ref<T> add(std::unique_ptr<T> b) {
    blocks.push_back(std::move(b));
    return Ref<T>{static_cast<int32_t>(blocks.size() - 1)};
  }
  template <class T>
  std::pair<Ref<T>, T*> emplace() {
    auto b = std::make_unique<T>();
    T* p = b.get();
    return {add(std::move(b)), p};
  }

  // "block 12 NiTriShape" for messages.
  std::string describe(size_t index) const;
};

// Creates an empty block of a known type, or nullptr for an unknown name.
std::unique_ptr<Block> make_block(std::string_view type);
// Every type name make_block knows, sorted.
std::vector<std::string_view> known_block_types();

// "4.0.0.2" for 0x04000002.
std::string version_string(uint32_t version);

}  // namespace lx::nif
