// Inputs found by fuzzing (fuzz/nif_fuzz.cpp, docs/RELIABILITY.md), each
// rebuilt here from code and required to fail with a clean FormatError.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "formats/nif/builder.h"
#include "formats/nif/model.h"

namespace lx::nif {
namespace {

using ::testing::HasSubstr;

// A chain of `levels` nodes under the root, each listing the next one twice,
// the last holding one shape: a valid file (no cycle, shallow) in which the
// shape is reached through 2^levels paths.
std::vector<uint8_t> doubling_chain(int levels, const Mesh& mesh) {
  Builder b;
  std::vector<Ref<NiNode>> chain{b.root()};
  for (int i = 0; i < levels; ++i) chain.push_back(b.add_node(chain.back(), "n"));
  b.add_shape(chain.back(), "shape", mesh);
  for (size_t i = 1; i < chain.size(); ++i) {
    auto* node = dynamic_cast<NiNode*>(b.file().blocks[static_cast<size_t>(chain[i].index)].get());
    node->children.push_back(node->children.front());
  }
  return b.write();
}

std::string model_error(const std::vector<uint8_t>& bytes) {
  File f = File::read(bytes);  // the file itself is fine
  try {
    build_model(f);
  } catch (const FormatError& e) {
    return e.what();
  }
  ADD_FAILURE() << "build_model succeeded";
  return {};
}

// Found as an out-of-memory: 19 levels give 524288 copies of the shape; with
// 1000 vertices that asked for gigabytes from a 14 KB file.
TEST(NifFuzzRegressions, SharedSubtreesAreCappedInShapes) {
  std::string e = model_error(doubling_chain(19, make_box({1, 1, 1})));
  EXPECT_THAT(e, HasSubstr("more than 65536 shapes"));
  EXPECT_THAT(e, HasSubstr("NiTriShape"));
}

TEST(NifFuzzRegressions, SharedSubtreesAreCappedInBytes) {
  Mesh big;
  for (int i = 0; i < 60000; ++i) big.positions.push_back({float(i), 0, 0});
  big.triangles.push_back({0, 1, 2});
  // 2^12 = 4096 copies of 60000 positions: 2.7 GiB.
  std::string e = model_error(doubling_chain(12, big));
  EXPECT_THAT(e, HasSubstr("MiB of vertex data"));
}

TEST(NifFuzzRegressions, ModestSharingStillBuilds) {
  File f = File::read(doubling_chain(3, make_box({1, 1, 1})));
  Model m = build_model(f);
  EXPECT_EQ(m.shapes.size(), 8u);
}

}  // namespace
}  // namespace lx::nif
