// The base of every NIF block, and typed links between blocks.
//
// Each block type lists its fields once, in a member template
// `fields(S& s)`, in file order. The same list is run by three visitors
// (stream.h): NifIn reads the fields, NifOut writes them, LinkCheck checks
// the links. Reader and writer therefore cannot drift apart: there is only
// one description of each layout.
#pragma once

#include <cstdint>
#include <string_view>
#include <type_traits>

namespace lx::nif {

class NifIn;
class NifOut;
class LinkCheck;

// A link down the graph (children, data, properties): a block index, or -1.
template <class T>
struct Ref {
  int32_t index = -1;
  Ref() = default;
  explicit Ref(int32_t i) : index(i) {}
  // A link to a subclass is a link to its base (Ref<NiNode> -> Ref<NiAVObject>).
  template <class U>
    requires std::is_base_of_v<T, U>
  Ref(Ref<U> other) : index(other.index) {}
  bool null() const { return index < 0; }
  friend bool operator==(const Ref&, const Ref&) = default;
};

// A link up the graph (controller target, skeleton root, bones): checked for
// range and type like a Ref, but not followed when looking for cycles.
template <class T>
struct Ptr {
  int32_t index = -1;
  Ptr() = default;
  explicit Ptr(int32_t i) : index(i) {}
  template <class U>
    requires std::is_base_of_v<T, U>
  Ptr(Ref<U> other) : index(other.index) {}
  bool null() const { return index < 0; }
  friend bool operator==(const Ptr&, const Ptr&) = default;
};

class Block {
 public:
  static constexpr std::string_view kTypeName = "NiObject";
  virtual ~Block() = default;
  // The type name stored in the file before the block ("NiTriShape").
  virtual std::string_view type() const = 0;
  virtual void read(NifIn& in) = 0;
  virtual void write(NifOut& out) const = 0;
  virtual void check_links(LinkCheck& check) = 0;
};

}  // namespace lx::nif

// In a class body: the name of an abstract NIF class and its field list.
#define LX_NIF_ABSTRACT(Name)                          \
  static constexpr std::string_view kTypeName = #Name; \
  template <class S>                                   \
  void fields(S& s)

// In a class body: a concrete block type with fields of its own (define
// `fields` in the family's .cpp and add LX_NIF_DEFINE(Name) there).
#define LX_NIF_BLOCK(Name)                                           \
  static constexpr std::string_view kTypeName = #Name;              \
  std::string_view type() const override { return kTypeName; }     \
  void read(::lx::nif::NifIn& in) override;                        \
  void write(::lx::nif::NifOut& out) const override;               \
  void check_links(::lx::nif::LinkCheck& check) override;          \
  template <class S>                                                \
  void fields(S& s)

// In a class body: a concrete type whose layout is its parent's.
#define LX_NIF_BLOCK_SAME(Name)                                  \
  static constexpr std::string_view kTypeName = #Name;          \
  std::string_view type() const override { return kTypeName; } \
  void read(::lx::nif::NifIn& in) override;                    \
  void write(::lx::nif::NifOut& out) const override;           \
  void check_links(::lx::nif::LinkCheck& check) override;

// In the family's .cpp: the three visits of a concrete type. The writer
// runs the same (non-const) field list; it never changes the block.
#define LX_NIF_DEFINE(Name)                                                                        \
  void Name::read(::lx::nif::NifIn& in) { fields(in); }                                            \
  void Name::write(::lx::nif::NifOut& out) const { const_cast<Name*>(this)->fields(out); }         \
  void Name::check_links(::lx::nif::LinkCheck& check) { fields(check); }

// In the family's .cpp: an abstract class's field list made available to
// the other families' .cpp files.
#define LX_NIF_INSTANTIATE(Name)                                 \
  template void Name::fields<::lx::nif::NifIn>(::lx::nif::NifIn&); \
  template void Name::fields<::lx::nif::NifOut>(::lx::nif::NifOut&); \
  template void Name::fields<::lx::nif::LinkCheck>(::lx::nif::LinkCheck&);
