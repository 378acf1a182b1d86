#include "formats/bsa/hash.h"

#include <gtest/gtest.h>

namespace lx::bsa {

TEST(BsaHash, FormatsVectors) {
  EXPECT_EQ(hash_path("meshes\\m\\probe_journeyman_01.nif"), (Hash{0x00020336, 0xBB500695}));
  EXPECT_EQ(hash_path("textures\\vfx_poison03.dds"), (Hash{0x7F7B615D, 0xFEB7B384}));
  EXPECT_EQ(hash_path("\xE9"), (Hash{0, 0xF4FFFFFF}));
  EXPECT_EQ(hash_path(""), (Hash{0, 0}));
}

TEST(BsaHash, HighBytesWidenSignedOrUnsigned) {
  // 0xE9 unsigned: t = 0xE9, rotation 9 -> 0xE9 << 23.
  EXPECT_EQ(hash_path_unsigned("\xE9"), (Hash{0, 0x74800000}));
  EXPECT_NE(hash_path("textures\\caf\xE9.dds"), hash_path_unsigned("textures\\caf\xE9.dds"));
  // In the low half too: the sign bits land in the upper bytes of `low`.
  EXPECT_EQ(hash_path("\xE9\xE9").lo, 0xFFFFFFE9u);
  EXPECT_EQ(hash_path_unsigned("\xE9\xE9").lo, 0xE9u);
  // ASCII names cannot tell the two apart.
  EXPECT_EQ(hash_path("meshes\\x\\ex_common_door_01.nif"), hash_path_unsigned("meshes\\x\\ex_common_door_01.nif"));
}

TEST(BsaHash, FoldsCaseAndSeparators) {
  Hash h = hash_path("meshes\\m\\probe_journeyman_01.nif");
  EXPECT_EQ(hash_path("Meshes/M/Probe_Journeyman_01.NIF"), h);
  EXPECT_EQ(hash_path("meshes/m\\probe_journeyman_01.nif"), h);
  // Only ASCII folds: 0xC9 ('É' in cp1252) is not 0xE9.
  EXPECT_NE(hash_path("\xC9"), hash_path("\xE9"));
}

TEST(BsaHash, RotationByZeroKeepsTheValue) {
  // ' ' (0x20) at j = 0 gives t & 31 == 0: the rotation must not be undefined.
  Hash h = hash_path("a ");
  EXPECT_EQ(h.lo, uint32_t{'a'});
  EXPECT_EQ(h.hi, 0x20u);
}

TEST(BsaHash, ValueOrdersLowThenHigh) {
  Hash a{1, 0xFFFFFFFF}, b{2, 0};
  EXPECT_LT(a, b);
  EXPECT_EQ(a.value(), 0x00000001FFFFFFFFull);
  EXPECT_EQ(Hash::from_value(a.value()), a);
  EXPECT_EQ(hash_hex(Hash{0x1C3C1149, 0x920D5F0C}), "1C3C1149920D5F0C");
  EXPECT_EQ(hash_hex(Hash{0, 5}), "0000000000000005");
}

}  // namespace lx::bsa
