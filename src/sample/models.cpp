#include "sample/models.h"

#include <cmath>
#include <numbers>

#include "formats/nif/builder.h"
#include "sample/geometry.h"
#include "sample/textures.h"

namespace lx::sample {

namespace {

using nif::Builder;
using nif::MaterialSpec;
using nif::Mesh;
using nif::NiNode;
using nif::Ref;

constexpr float kPi = std::numbers::pi_v<float>;
using Profile = std::vector<std::pair<float, float>>;

MaterialSpec material(nif::Color3 diffuse = {1, 1, 1}) {
  MaterialSpec m;
  m.ambient = diffuse;
  m.diffuse = diffuse;
  return m;
}

// How a shape names its texture. Most use the vanilla form ("lx\x.tga",
// resolved to textures\lx\x.dds); some the full path, which the game keeps
// from the "textures\" on.
enum class Naming { Vanilla, FullPath };

std::string texture_name(Tex t, Naming naming) {
  return naming == Naming::Vanilla ? texture_ref(t) : texture_archive_path(t);
}

Ref<nif::NiTriShape> add_part(Builder& b, Ref<NiNode> parent, std::string name, const Mesh& mesh, Tex tex,
                              const MaterialSpec& mat = material(), Naming naming = Naming::Vanilla) {
  auto shape = b.add_shape(parent, std::move(name), mesh);
  b.add_texture(shape, texture_name(tex, naming));
  b.add_material(shape, mat);
  return shape;
}

// A flame under an "AttachLight" node at `at`: emissive, with the flame
// texture as base and its glow map in the glow slot.
void add_flame(Builder& b, Vec3 at, float scale) {
  nif::Transform t;
  t.translation = at;
  auto attach = b.add_node(b.root(), "AttachLight", t);
  MeshBuilder m;
  Profile p{{0, -4}, {2.5f, -2}, {3, 1}, {2, 5}, {0, 10}};
  for (auto& [r, z] : p) {
    r *= scale;
    z *= scale;
  }
  m.lathe(0, 0, p, 8, 16 * scale);
  auto shape = b.add_shape(attach, "Flame", m.take());
  b.add_texturing(shape, nif::TexturingSpec{}
                             .base({texture_ref(Tex::Flame)})
                             .glow({texture_ref(Tex::FlameGlow)}));
  MaterialSpec mat = material();
  mat.name = "Flame";
  mat.emissive = {1.0f, 0.85f, 0.5f};
  b.add_material(shape, mat);
}

std::vector<uint8_t> floor_tile() {
  Builder b;
  MeshBuilder m;
  m.box({-kTileSize / 2, -kTileSize / 2, -16}, {kTileSize / 2, kTileSize / 2, 0}, kTileSize);
  add_part(b, b.root(), "Tile", m.take(), Tex::Floor);
  return b.write();
}

std::vector<uint8_t> ceiling() {
  Builder b;
  float h = kCeilingSize / 2;
  MeshBuilder panel, beam;
  panel.box({-h, -h, 0}, {h, h, 16}, 256);
  beam.box({-h, -16, -32}, {h, 16, 0}, 128);
  add_part(b, b.root(), "Panel", panel.take(), Tex::Plaster);
  add_part(b, b.root(), "Beam", beam.take(), Tex::Wood, material({0.7f, 0.6f, 0.5f}));
  return b.write();
}

std::vector<uint8_t> wall() {
  Builder b;
  MeshBuilder m;
  m.box({-kWallWidth / 2, -kWallThickness / 2, 0}, {kWallWidth / 2, kWallThickness / 2, kWallHeight}, 256);
  add_part(b, b.root(), "Wall", m.take(), Tex::Stone);
  return b.write();
}

// A wall with a round-headed door: two jambs and an arched head.
std::vector<uint8_t> wall_door() {
  Builder b;
  MeshBuilder m;
  float hw = kWallWidth / 2, ht = kWallThickness / 2, hd = kDoorWidth / 2;
  float spring = kDoorHeight - hd;
  m.box({-hw, -ht, 0}, {-hd, ht, spring}, 256);
  m.box({hd, -ht, 0}, {hw, ht, spring}, 256);
  m.arch_slab(hw, ht, spring, kWallHeight, hd, 12, 256);
  add_part(b, b.root(), "Wall", m.take(), Tex::Stone);
  return b.write();
}

std::vector<uint8_t> pillar() {
  Builder b;
  MeshBuilder stone, shaft;
  stone.box({-56, -56, 0}, {56, 56, 32}, 128);
  stone.box({-56, -56, kWallHeight - 48}, {56, 56, kWallHeight}, 128);
  shaft.lathe(0, 0, {{40, 32}, {42, 160}, {40, 300}, {36, kWallHeight - 48}}, 16, 128);
  add_part(b, b.root(), "Base and Capital", stone.take(), Tex::Stone);
  add_part(b, b.root(), "Shaft", shaft.take(), Tex::Marble);
  return b.write();
}

std::vector<uint8_t> arch() {
  Builder b;
  MeshBuilder m;
  // Springs just below the pillars' capitals, spans between their shafts.
  m.arch_slab(kPillarSpacing / 2, 24, 340, kWallHeight, kPillarSpacing / 2 - 40, 16, 256);
  add_part(b, b.root(), "Arch", m.take(), Tex::Stone);
  return b.write();
}

std::vector<uint8_t> crate() {
  Builder b;
  float h = kCrateSize / 2;
  MeshBuilder body, frame;
  body.box_unit_uv({-h + 2, -h + 2, 0}, {h - 2, h - 2, kCrateSize});
  // Corner posts and the rails round the top and bottom, standing proud of
  // the boards.
  for (float sx : {-1.0f, 1.0f})
    for (float sy : {-1.0f, 1.0f})
      frame.box({sx > 0 ? h - 8 : -h, sy > 0 ? h - 8 : -h, 0}, {sx > 0 ? h : -h + 8, sy > 0 ? h : -h + 8, kCrateSize}, 64);
  for (float z : {0.0f, kCrateSize - 8}) {
    for (float s : {-1.0f, 1.0f}) {
      frame.box({-h + 8, s > 0 ? h - 8 : -h, z}, {h - 8, s > 0 ? h : -h + 8, z + 8}, 64);
      frame.box({s > 0 ? h - 8 : -h, -h + 8, z}, {s > 0 ? h : -h + 8, h - 8, z + 8}, 64);
    }
  }
  add_part(b, b.root(), "Boards", body.take(), Tex::Wood);
  add_part(b, b.root(), "Frame", frame.take(), Tex::Wood, material({0.55f, 0.5f, 0.45f}));
  return b.write();
}

std::vector<uint8_t> barrel() {
  Builder b;
  MeshBuilder staves, hoops;
  staves.lathe(0, 0, {{0, 0}, {34, 0}, {38, 14}, {42, 56}, {38, 98}, {34, kBarrelHeight}, {0, kBarrelHeight}}, 16, 96);
  hoops.lathe(0, 0, {{40, 16}, {40, 28}}, 16, 64);
  hoops.lathe(0, 0, {{40, 84}, {40, 96}}, 16, 64);
  add_part(b, b.root(), "Staves", staves.take(), Tex::Wood);
  add_part(b, b.root(), "Hoops", hoops.take(), Tex::Metal);
  return b.write();
}

std::vector<uint8_t> table() {
  Builder b;
  MeshBuilder m;
  float hl = kTableLength / 2, hd = kTableDepth / 2;
  m.box({-hl, -hd, kTableHeight - 8}, {hl, hd, kTableHeight}, 128);
  for (float sx : {-1.0f, 1.0f})
    for (float sy : {-1.0f, 1.0f})
      m.box({sx * (hl - 8) - 4, sy * (hd - 8) - 4, 0}, {sx * (hl - 8) + 4, sy * (hd - 8) + 4, kTableHeight - 8}, 128);
  add_part(b, b.root(), "Table", m.take(), Tex::Wood);
  return b.write();
}

// A candle in a dish; the flame (and the light) 36 units up.
std::vector<uint8_t> candle() {
  Builder b;
  MeshBuilder dish, wax;
  dish.lathe(0, 0, {{0, 0}, {10, 0}, {10, 2}, {5, 3}, {5, 6}, {0, 6}}, 12, 32);
  wax.cylinder(0, 0, 6, 30, 3.5f, 10, 32);
  add_part(b, b.root(), "Dish", dish.take(), Tex::Metal);
  add_part(b, b.root(), "Wax", wax.take(), Tex::Plaster, material({1.0f, 0.95f, 0.8f}));
  add_flame(b, {0, 0, 34}, 1);
  return b.write();
}

// A torch in a bracket on a wall: back plate on y = 0, torch 24 out.
std::vector<uint8_t> wall_torch() {
  Builder b;
  MeshBuilder iron, stick;
  iron.box({-8, 0, -16}, {8, 4, 16}, 32);
  iron.box({-3, 4, -4}, {3, 20, 4}, 32);
  iron.lathe(0, 24, {{7, -6}, {7, 6}}, 12, 32);
  stick.lathe(0, 24, {{0, -40}, {4, -40}, {6, 20}, {0, 20}}, 10, 64);
  add_part(b, b.root(), "Bracket", iron.take(), Tex::Metal);
  add_part(b, b.root(), "Torch", stick.take(), Tex::Wood);
  add_flame(b, {0, 24, 28}, 2.2f);
  return b.write();
}

// A rug lying 1 unit above the floor. Its fringe is in the texture's
// alpha (0 or 255), cut out by an alpha test at 128.
std::vector<uint8_t> rug() {
  Builder b;
  MeshBuilder m;
  float hl = kRugLength / 2, hw = kRugWidth / 2;
  // The texture's v runs along the rug's length, so the fringe rows (the
  // image's top and bottom) lie at the two short ends.
  m.quad({-hl, -hw, 1}, {hl, -hw, 1}, {hl, hw, 1}, {-hl, hw, 1}, {0, 0, 1}, {0, 0}, {0, 1}, {1, 1}, {1, 0});
  auto shape = add_part(b, b.root(), "Rug", m.take(), Tex::Rug);
  nif::AlphaSpec alpha;
  alpha.blend = false;
  alpha.test = true;
  alpha.test_function = nif::NiAlphaProperty::kGreaterEqual;
  alpha.threshold = 128;
  b.add_alpha(shape, alpha);
  return b.write();
}

// A banner hanging from a rod 12 units off the wall, its cloth rippled and
// blended (smooth alpha), drawn from both sides.
std::vector<uint8_t> banner() {
  Builder b;
  MeshBuilder rod_z, rod, cloth;
  rod_z.cylinder(0, 0, -72, 72, 3, 8, 64);
  nif::Transform turn;  // the Z axis onto X
  turn.rotation = nif::to_matrix(nif::axis_angle({0, 1, 0}, kPi / 2));
  turn.translation = {0, 12, 0};
  rod.append(rod_z.take(), turn);
  constexpr int kCols = 4, kRows = 8;
  constexpr float kW = 128, kH = 256;
  auto y_at = [](float x, float z) { return 12 + 3 * std::sin(x / 20 + z / 50); };
  for (int r = 0; r <= kRows; ++r)
    for (int c = 0; c <= kCols; ++c) {
      float x = -kW / 2 + kW * static_cast<float>(c) / kCols, z = -kH * static_cast<float>(r) / kRows;
      // The surface y = f(x, z): its normal is (-df/dx, 1, -df/dz).
      float dx = 3 * std::cos(x / 20 + z / 50) / 20, dz = 3 * std::cos(x / 20 + z / 50) / 50;
      cloth.vertex({x, y_at(x, z), z}, {-dx, 1, -dz}, {static_cast<float>(c) / kCols, static_cast<float>(r) / kRows});
    }
  for (int r = 0; r < kRows; ++r)
    for (int c = 0; c < kCols; ++c) {
      auto a = static_cast<uint16_t>(r * (kCols + 1) + c), bb = static_cast<uint16_t>(a + 1);
      auto d = static_cast<uint16_t>(a + kCols + 1), e = static_cast<uint16_t>(d + 1);
      // Rows run down (-Z) and columns along +X: (a, d, e) faces +Y.
      cloth.triangle(a, d, e);
      cloth.triangle(a, e, bb);
    }
  add_part(b, b.root(), "Rod", rod.take(), Tex::Metal);
  auto shape = add_part(b, b.root(), "Cloth", cloth.take(), Tex::Banner);
  b.add_alpha(shape, nif::AlphaSpec{});
  b.add_two_sided(shape);
  return b.write();
}

const Profile kFigure = {{0, 64},   {44, 64},  {44, 76},  {30, 84},  {24, 130}, {34, 180}, {36, 210},
                         {22, 238}, {14, 250}, {20, 262}, {21, 280}, {12, 298}, {0, 304}};

std::vector<uint8_t> statue(bool gilded) {
  Builder b;
  MeshBuilder plinth, figure;
  plinth.box({-64, -64, 0}, {64, 64, 64}, 128);
  figure.lathe(0, 0, kFigure, 20, 128);
  add_part(b, b.root(), "Plinth", plinth.take(), Tex::Stone);
  if (gilded) {
    MaterialSpec gold = material({1.0f, 0.78f, 0.34f});
    gold.name = "Gold";
    gold.specular = {1.0f, 0.9f, 0.6f};
    gold.glossiness = 40;
    add_part(b, b.root(), "Figure", figure.take(), Tex::Metal, gold);
  } else {
    add_part(b, b.root(), "Figure", figure.take(), Tex::Marble);
  }
  return b.write();
}

std::vector<uint8_t> goblet() {
  Builder b;
  MeshBuilder m;
  // Up the outside, over the lip and down the inside.
  m.lathe(0, 0, {{0, 0}, {9, 0}, {9, 1.5f}, {2.5f, 4}, {2, 14}, {7, 18}, {10, 30}, {9, 30}, {6.5f, 19}, {0, 18}}, 12, 32);
  add_part(b, b.root(), "Goblet", m.take(), Tex::Metal, material({0.95f, 0.8f, 0.45f}));
  return b.write();
}

// A lumpy rock, half sunk; vertex colours darken its underside.
std::vector<uint8_t> rock() {
  Builder b;
  MeshBuilder m(true);
  m.set_color({0.95f, 0.92f, 0.88f, 1});
  m.blob({0, 0, 24}, {96, 80, 64}, 0.25f, 201, 8, 12, 128);
  add_part(b, b.root(), "Rock", m.take(), Tex::Rock);
  return b.write();
}

std::vector<uint8_t> tree() {
  Builder b;
  MeshBuilder trunk, crown(true);
  trunk.lathe(0, 0, {{18, -32}, {14, 120}, {10, 260}, {0, 330}}, 10, 96);
  crown.set_color({0.9f, 1.0f, 0.9f, 1});
  crown.blob({0, 0, 320}, {130, 130, 110}, 0.2f, 211, 8, 12, 128);
  crown.blob({60, 40, 400}, {90, 90, 80}, 0.2f, 212, 6, 10, 128);
  crown.blob({-50, -30, 380}, {100, 100, 80}, 0.2f, 213, 6, 10, 128);
  add_part(b, b.root(), "Trunk", trunk.take(), Tex::Wood, material({0.6f, 0.5f, 0.45f}));
  add_part(b, b.root(), "Crown", crown.take(), Tex::Leaves);
  return b.write();
}

// A plastered hut with a pitched wooden roof and a door facing +Y. Its
// walls reach 96 below the floor so that it can stand on a slope.
std::vector<uint8_t> hut() {
  Builder b;
  MeshBuilder walls, roof, floor;
  constexpr float kX = 192, kY = 160, kT = 16, kTop = 256, kSkirt = -96, kDoor = 48, kDoorTop = 200;
  walls.box({-kX, -kY, kSkirt}, {kX, -kY + kT, kTop}, 128);
  walls.box({-kX, -kY + kT, kSkirt}, {-kX + kT, kY - kT, kTop}, 128);
  walls.box({kX - kT, -kY + kT, kSkirt}, {kX, kY - kT, kTop}, 128);
  walls.box({-kX, kY - kT, kSkirt}, {-kDoor, kY, kTop}, 128);
  walls.box({kDoor, kY - kT, kSkirt}, {kX, kY, kTop}, 128);
  walls.box({-kDoor, kY - kT, kDoorTop}, {kDoor, kY, kTop}, 128);
  // Gables, inside and out.
  constexpr float kApex = 392;
  for (float sx : {-1.0f, 1.0f})
    for (float side : {-1.0f, 1.0f}) {
      float x = sx * (side > 0 ? kX : kX - kT);
      Vec3 a{x, -kY, kTop}, c{x, kY, kTop}, apex{x, 0, kApex};
      walls.triangle_face(a, c, apex, {sx * side, 0, 0}, {-kY / 128, 0}, {kY / 128, 0}, {0, -(kApex - kTop) / 128});
    }
  floor.box({-kX + kT, -kY + kT, -8}, {kX - kT, kY - kT, 0}, 128);
  // Two roof slopes from the eaves (overhanging by 32) to the ridge, each
  // with an underside.
  constexpr float kEaveY = kY + 32, kEaveZ = 240, kRidgeZ = 400, kRoofX = kX + 16;
  for (float s : {-1.0f, 1.0f}) {
    Vec3 up = {0, s * (kRidgeZ - kEaveZ), kEaveY};
    Vec3 a{-kRoofX, s * kEaveY, kEaveZ}, bb{kRoofX, s * kEaveY, kEaveZ}, c{kRoofX, 0, kRidgeZ}, d{-kRoofX, 0, kRidgeZ};
    float slope = std::sqrt(kEaveY * kEaveY + (kRidgeZ - kEaveZ) * (kRidgeZ - kEaveZ)) / 128;
    roof.quad(a, bb, c, d, up, {0, slope}, {kRoofX / 64, slope}, {kRoofX / 64, 0}, {0, 0});
    Vec3 off{0, 0, -10};
    roof.quad(a + off, bb + off, c + off, d + off, up * -1.0f, {0, slope}, {kRoofX / 64, slope}, {kRoofX / 64, 0},
              {0, 0});
  }
  add_part(b, b.root(), "Walls", walls.take(), Tex::Plaster, material(), Naming::FullPath);
  add_part(b, b.root(), "Floor", floor.take(), Tex::Wood, material(), Naming::FullPath);
  add_part(b, b.root(), "Roof", roof.take(), Tex::Wood, material({0.75f, 0.65f, 0.55f}), Naming::FullPath);
  return b.write();
}

// A jetty running +Y from its origin: planks on two stringers, on posts
// that reach 384 down.
std::vector<uint8_t> dock() {
  Builder b;
  MeshBuilder deck, posts;
  for (int k = 0; k < 24; ++k) {
    float y0 = 32.0f * static_cast<float>(k);
    deck.box({-80, y0 + 1, -8}, {80, y0 + 31, 0}, 128);
  }
  deck.box({-72, 0, -24}, {-56, kDockLength, -8}, 128);
  deck.box({56, 0, -24}, {72, kDockLength, -8}, 128);
  for (float x : {-64.0f, 64.0f})
    for (float y : {16.0f, 256.0f, 512.0f, 752.0f}) posts.cylinder(x, y, -384, 8, 10, 8, 64);
  add_part(b, b.root(), "Deck", deck.take(), Tex::Wood, material(), Naming::FullPath);
  add_part(b, b.root(), "Posts", posts.take(), Tex::Wood, material({0.5f, 0.45f, 0.4f}), Naming::FullPath);
  return b.write();
}

}  // namespace

std::string_view model_stem(Model m) {
  switch (m) {
    case Model::FloorTile: return "floor_tile";
    case Model::Ceiling: return "ceiling";
    case Model::Wall: return "wall";
    case Model::WallDoor: return "wall_door";
    case Model::Pillar: return "pillar";
    case Model::Arch: return "arch";
    case Model::Crate: return "crate";
    case Model::Barrel: return "barrel";
    case Model::Table: return "table";
    case Model::Candle: return "candle";
    case Model::WallTorch: return "wall_torch";
    case Model::Rug: return "rug";
    case Model::Banner: return "banner";
    case Model::Statue: return "statue";
    case Model::StatueGilded: return "statue_gilded";
    case Model::Goblet: return "goblet";
    case Model::Rock: return "rock";
    case Model::Tree: return "tree";
    case Model::Hut: return "hut";
    case Model::Dock: return "dock";
    case Model::kCount: break;
  }
  return "unknown";
}

std::string model_ref(Model m) { return "lx\\" + std::string(model_stem(m)) + ".nif"; }
std::string model_archive_path(Model m) { return "meshes\\" + model_ref(m); }

std::vector<uint8_t> make_model(Model m) {
  switch (m) {
    case Model::FloorTile: return floor_tile();
    case Model::Ceiling: return ceiling();
    case Model::Wall: return wall();
    case Model::WallDoor: return wall_door();
    case Model::Pillar: return pillar();
    case Model::Arch: return arch();
    case Model::Crate: return crate();
    case Model::Barrel: return barrel();
    case Model::Table: return table();
    case Model::Candle: return candle();
    case Model::WallTorch: return wall_torch();
    case Model::Rug: return rug();
    case Model::Banner: return banner();
    case Model::Statue: return statue(false);
    case Model::StatueGilded: return statue(true);
    case Model::Goblet: return goblet();
    case Model::Rock: return rock();
    case Model::Tree: return tree();
    case Model::Hut: return hut();
    case Model::Dock: return dock();
    case Model::kCount: break;
  }
  return {};
}

std::vector<ModelFile> make_models() {
  std::vector<ModelFile> out;
  out.reserve(kModelCount);
  for (size_t i = 0; i < kModelCount; ++i) {
    Model m = static_cast<Model>(i);
    out.push_back({m, model_archive_path(m), make_model(m)});
  }
  return out;
}

}  // namespace lx::sample
