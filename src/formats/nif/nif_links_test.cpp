// Bad input on hand-made files: links out of range, of the wrong type or in
// a cycle; unknown block types; counts larger than the file; trees too deep.
// Each is a valid file written by the Builder with a few bytes changed.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstring>

#include "formats/nif/builder.h"
#include "formats/nif/stream.h"

namespace lx::nif {
namespace {

using ::testing::HasSubstr;

// Root NiNode (0) -> NiTriShape "box" (1) -> NiTriShapeData (2), plus a
// NiMaterialProperty (3) on the shape and a second NiNode (4) under the root.
struct Sample {
  std::vector<uint8_t> bytes;
  File file;
};
Sample sample() {
  Builder b;
  auto box = b.add_shape(b.root(), "box", make_box({1, 1, 1}));
  b.add_material(box, {});
  b.add_node(b.root(), "second");
  Sample s;
  s.bytes = b.write();
  s.file = File::read(s.bytes);
  return s;
}

void put_i32(std::vector<uint8_t>& b, uint64_t at, int32_t v) { std::memcpy(b.data() + at, &v, 4); }

// NiNode ends with: children count, children, effects count (0).
uint64_t child_link(const Sample& s, size_t node, size_t nth_child) {
  auto* n = dynamic_cast<const NiNode*>(s.file.blocks[node].get());
  return s.file.spans[node].end - 4 - 4 * (n->children.size() - nth_child);
}

std::string read_error(const std::vector<uint8_t>& bytes) {
  try {
    File::read(bytes);
  } catch (const FormatError& e) {
    return e.what();
  }
  ADD_FAILURE() << "read succeeded";
  return {};
}

TEST(NifLinks, SampleIsValid) {
  Sample s = sample();
  ASSERT_EQ(s.file.size(), 5u);
  EXPECT_EQ(s.file.blocks[0]->type(), "NiNode");
  EXPECT_EQ(s.file.blocks[1]->type(), "NiTriShape");
  EXPECT_EQ(s.file.blocks[3]->type(), "NiMaterialProperty");
  EXPECT_EQ(s.file.blocks[4]->type(), "NiNode");
}

TEST(NifLinks, OutOfRangeLinkNamesTheBlock) {
  Sample s = sample();
  put_i32(s.bytes, child_link(s, 0, 0), 99);
  std::string e = read_error(s.bytes);
  EXPECT_THAT(e, HasSubstr("block 0 NiNode at 0x30"));
  EXPECT_THAT(e, HasSubstr("link to block 99 is out of range (5 blocks)"));
  put_i32(s.bytes, child_link(s, 0, 0), -7);
  EXPECT_THAT(read_error(s.bytes), HasSubstr("link to block -7 is out of range"));
}

TEST(NifLinks, WrongTypeLinkNamesBothTypes) {
  Sample s = sample();
  put_i32(s.bytes, child_link(s, 0, 0), 3);  // a property as a child
  std::string e = read_error(s.bytes);
  EXPECT_THAT(e, HasSubstr("block 0 NiNode"));
  EXPECT_THAT(e, HasSubstr("link to block 3 (NiMaterialProperty) where a NiAVObject is expected"));

  // A shape's data must be of its own kind, not just any NiGeometryData:
  // point the NiTriShape's data link at a node instead.
  Sample t = sample();
  auto* shape = dynamic_cast<const NiTriShape*>(t.file.blocks[1].get());
  ASSERT_NE(shape, nullptr);
  // data and skin instance are the shape's last 8 bytes.
  put_i32(t.bytes, t.file.spans[1].end - 8, 4);
  e = read_error(t.bytes);
  EXPECT_THAT(e, HasSubstr("block 1 NiTriShape"));
  EXPECT_THAT(e, HasSubstr("where a NiGeometryData is expected"));

  // Geometry data of the wrong kind: strips data under a NiTriShape.
  Builder b;
  auto box = b.add_shape(b.root(), "box", make_box({1, 1, 1}));
  Ref<NiTriStripsData> strips = b.file().add(std::make_unique<NiTriStripsData>());
  std::vector<uint8_t> bytes = b.write();
  File f = File::read(bytes);
  put_i32(bytes, f.spans[static_cast<size_t>(box.index)].end - 8, strips.index);
  e = read_error(bytes);
  EXPECT_THAT(e, HasSubstr("block 1 NiTriShape"));
  EXPECT_THAT(e, HasSubstr("link to block 3 (NiTriStripsData) where a NiTriShapeData is expected"));
}

TEST(NifLinks, CycleIsRefused) {
  Sample s = sample();
  // The second node (4) gets the root as its child: 0 -> 4 -> 0.
  Builder b;
  auto n = b.add_node(b.root(), "loop");
  b.file().get_mut(n)->children.push_back(b.root());
  EXPECT_THAT([&] {
    try {
      b.write();
    } catch (const FormatError& e) {
      return std::string(e.what());
    }
    return std::string();
  }(), HasSubstr("links form a cycle: block 0 NiNode -> block 1 NiNode -> block 0 NiNode"));

  // The same in bytes: make the root's second child the root itself.
  put_i32(s.bytes, child_link(s, 0, 1), 0);
  EXPECT_THAT(read_error(s.bytes), HasSubstr("cycle"));
}

TEST(NifLinks, UnknownBlockTypeStopsWithNameAndOffset) {
  Sample s = sample();
  uint64_t at = s.file.spans[3].offset;  // "NiMaterialProperty"
  std::memcpy(s.bytes.data() + at + 4, "NiMaterialPropertx", 18);
  std::string e = read_error(s.bytes);
  EXPECT_THAT(e, HasSubstr("unknown block type 'NiMaterialPropertx'"));
  EXPECT_THAT(e, HasSubstr(hex_offset(at)));
  EXPECT_THAT(e, HasSubstr("block 3"));
}

TEST(NifLinks, CountsLargerThanTheFileFailBeforeAllocating) {
  Sample s = sample();
  auto big = s.bytes;
  put_i32(big, 44, 0x7FFFFFFF);  // the block count
  EXPECT_THAT(read_error(big), HasSubstr("block count"));

  // The root's child count.
  auto kids = s.bytes;
  put_i32(kids, child_link(s, 0, 0) - 4, 0x40000000);
  EXPECT_THAT(read_error(kids), HasSubstr("remain"));

  // The name length of the root.
  auto name = s.bytes;
  put_i32(name, s.file.spans[0].offset + 10, -16);
  EXPECT_THAT(read_error(name), HasSubstr("string"));
}

TEST(NifLinks, RootsAreChecked) {
  Sample s = sample();
  put_i32(s.bytes, s.bytes.size() - 4, 5);
  EXPECT_THAT(read_error(s.bytes), HasSubstr("root 0 is block 5, out of range"));
}

TEST(NifLinks, TreesDeeperThanTheLimitAreRefused) {
  Builder b;
  Ref<NiNode> n = b.root();
  for (size_t i = 0; i < File::kMaxNodeDepth; ++i) n = b.add_node(n, "n");
  EXPECT_THROW(b.write(), FormatError);
  // One level less is fine.
  Builder c;
  n = c.root();
  for (size_t i = 1; i < File::kMaxNodeDepth; ++i) n = c.add_node(n, "n");
  EXPECT_NO_THROW(File::read(c.write()));
}

TEST(NifLinks, WriterRefusesCountsThatDisagreeWithArrays) {
  Builder b;
  auto box = b.add_shape(b.root(), "box", make_box({1, 1, 1}));
  auto* data = b.file().get_mut(Ref<NiTriShapeData>(b.file().get(box)->data.index));
  data->num_vertices = 3;
  try {
    b.write();
    ADD_FAILURE() << "wrote a bad count";
  } catch (const FormatError& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr("block 2 NiTriShapeData"));
    EXPECT_THAT(std::string(e.what()), HasSubstr("24 elements where its count field says 3"));
  }
}

}  // namespace
}  // namespace lx::nif
