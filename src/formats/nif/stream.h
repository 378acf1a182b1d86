// The three visitors that run a block's field list (see block.h):
//   NifIn      reads each field from a ByteReader; every count is checked
//              against the bytes that remain before anything is allocated;
//   NifOut     appends each field to a ByteWriter, and refuses a count that
//              does not match its array or does not fit its field;
//   LinkCheck  ignores plain fields and checks each link's range and type.
// They share one vocabulary, so a field list reads the same for all three.
#pragma once

#include <cstring>
#include <limits>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "core/byte_reader.h"
#include "core/byte_writer.h"
#include "core/error.h"
#include "formats/nif/block.h"
#include "formats/nif/types.h"

namespace lx::nif {

// Tags naming the integer type of a count stored just before its array.
template <class C>
struct Count {};
inline constexpr Count<uint16_t> u16_count;
inline constexpr Count<uint32_t> u32_count;

// The size of an array whose count is stored apart from it (a count, then
// other fields, then the array): the writer's value for that count field.
template <class C, class V>
C count_of(const V& v) {
  if (v.size() > std::numeric_limits<C>::max())
    throw FormatError(fmt::format("array of {} elements does not fit a {}-bit count", v.size(), sizeof(C) * 8));
  return static_cast<C>(v.size());
}

class NifIn {
 public:
  static constexpr bool kReading = true;
  explicit NifIn(ByteReader& r) : r_(r) {}
  ByteReader& reader() { return r_; }

  void u8(uint8_t& v) { v = r_.u8(); }
  void i16(int16_t& v) { v = r_.i16(); }
  void u16(uint16_t& v) { v = r_.u16(); }
  void u32(uint32_t& v) { v = r_.u32(); }
  void i32(int32_t& v) { v = r_.i32(); }
  void f32(float& v) { v = r_.f32(); }
  template <class T>
  void pod(T& v) {
    static_assert(kDiskPod<T>);
    v = r_.read<T>();
  }
  // u32 length, then that many bytes, no NUL.
  void str(std::string& s) {
    uint32_t n = r_.u32();
    s.assign(r_.chars(r_.require_count(n, 1, "string")));
  }

  template <class T>
  void pods(std::vector<T>& v, size_t n) {
    static_assert(kDiskPod<T>);
    // ByteReader::array would memcpy from a null pointer for an empty
    // vector; an empty array needs no copy anyway.
    if (n == 0) {
      v.clear();
      return;
    }
    r_.array<T>(n, v);
  }
  template <class T, class C>
  void pods(std::vector<T>& v, Count<C>) {
    pods(v, static_cast<size_t>(r_.read<C>()));
  }

  template <class T>
  void ref(Ref<T>& l) { l.index = r_.i32(); }
  template <class T>
  void ptr(Ptr<T>& l) { l.index = r_.i32(); }
  template <class T, class C>
  void refs(std::vector<Ref<T>>& v, Count<C>) { links(v, r_.read<C>()); }
  template <class T, class C>
  void ptrs(std::vector<Ptr<T>>& v, Count<C>) { links(v, r_.read<C>()); }
  template <class T, class U>
  void expect(Ref<U>&) {}

  // n elements of a structured type, each read by f(element); `min_bytes`
  // is the least an element can take, so that a huge n fails before the
  // vector is sized.
  template <class T, class F>
  void each(std::vector<T>& v, size_t n, size_t min_bytes, F&& f) {
    r_.require_count(n, min_bytes);
    v.clear();
    v.resize(n);
    for (T& e : v) f(e);
  }
  template <class T, class C, class F>
  void each(std::vector<T>& v, Count<C>, size_t min_bytes, F&& f) {
    each(v, static_cast<size_t>(r_.read<C>()), min_bytes, std::forward<F>(f));
  }

 private:
  template <class L>
  void links(std::vector<L>& v, uint64_t n) {
    r_.require_count(n, 4, "links");
    v.resize(static_cast<size_t>(n));
    for (L& l : v) l.index = r_.i32();
  }
  ByteReader& r_;
};

class NifOut {
 public:
  static constexpr bool kReading = false;
  explicit NifOut(ByteWriter& w) : w_(w) {}

  void u8(const uint8_t& v) { w_.u8(v); }
  void i16(const int16_t& v) { w_.i16(v); }
  void u16(const uint16_t& v) { w_.u16(v); }
  void u32(const uint32_t& v) { w_.u32(v); }
  void i32(const int32_t& v) { w_.i32(v); }
  void f32(const float& v) { w_.f32(v); }
  template <class T>
  void pod(const T& v) {
    static_assert(kDiskPod<T>);
    w_.put(v);
  }
  void str(const std::string& s) {
    w_.u32(fit<uint32_t>(s.size(), "string"));
    w_.chars(s);
  }

  template <class T>
  void pods(const std::vector<T>& v, size_t n) {
    static_assert(kDiskPod<T>);
    match(v.size(), n);
    w_.bytes({reinterpret_cast<const uint8_t*>(v.data()), v.size() * sizeof(T)});
  }
  template <class T, class C>
  void pods(const std::vector<T>& v, Count<C>) {
    w_.put(fit<C>(v.size(), "array"));
    pods(v, v.size());
  }

  template <class T>
  void ref(const Ref<T>& l) { w_.i32(l.index); }
  template <class T>
  void ptr(const Ptr<T>& l) { w_.i32(l.index); }
  template <class T, class C>
  void refs(const std::vector<Ref<T>>& v, Count<C>) { links(v, Count<C>{}); }
  template <class T, class C>
  void ptrs(const std::vector<Ptr<T>>& v, Count<C>) { links(v, Count<C>{}); }
  template <class T, class U>
  void expect(const Ref<U>&) {}

  template <class T, class F>
  void each(std::vector<T>& v, size_t n, size_t, F&& f) {
    match(v.size(), n);
    for (T& e : v) f(e);
  }
  template <class T, class C, class F>
  void each(std::vector<T>& v, Count<C>, size_t, F&& f) {
    w_.put(fit<C>(v.size(), "array"));
    for (T& e : v) f(e);
  }

  // A count that must fit its field's integer type.
  template <class C>
  static C fit(size_t n, std::string_view what) {
    if (n > std::numeric_limits<C>::max())
      throw FormatError(fmt::format("{} of {} elements does not fit a {}-bit count", what, n, sizeof(C) * 8));
    return static_cast<C>(n);
  }

 private:
  static void match(size_t have, size_t count) {
    if (have != count)
      throw FormatError(fmt::format("array has {} elements where its count field says {}", have, count));
  }
  template <class L, class C>
  void links(const std::vector<L>& v, Count<C>) {
    w_.put(fit<C>(v.size(), "link list"));
    for (const L& l : v) w_.i32(l.index);
  }
  ByteWriter& w_;
};

// Checks links against the list of blocks: -1 or an index in range, naming
// a block of the expected class. Down links (Ref) are also recorded, so
// that the file can look for cycles once every block was visited.
class LinkCheck {
 public:
  static constexpr bool kReading = false;
  explicit LinkCheck(const std::vector<std::unique_ptr<Block>>& blocks)
      : blocks_(blocks), down_(blocks.size()) {}

  void begin(size_t block) { current_ = block; }
  const std::vector<std::vector<int32_t>>& down_links() const { return down_; }

  template <class T>
  void u8(T&) {}
  template <class T>
  void i16(T&) {}
  template <class T>
  void u16(T&) {}
  template <class T>
  void u32(T&) {}
  template <class T>
  void i32(T&) {}
  template <class T>
  void f32(T&) {}
  template <class T>
  void pod(T&) {}
  void str(std::string&) {}
  template <class T, class N>
  void pods(std::vector<T>&, N) {}

  template <class T>
  void ref(Ref<T>& l) {
    check<T>(l.index);
    if (l.index >= 0) down_[current_].push_back(l.index);
  }
  template <class T>
  void ptr(Ptr<T>& l) { check<T>(l.index); }
  template <class T, class C>
  void refs(std::vector<Ref<T>>& v, Count<C>) {
    for (auto& l : v) ref(l);
  }
  template <class T, class C>
  void ptrs(std::vector<Ptr<T>>& v, Count<C>) {
    for (auto& l : v) ptr(l);
  }
  // A link whose field allows a base class but whose owner needs more (a
  // NiTriShape's NiGeometryData must be a NiTriShapeData).
  template <class T, class U>
  void expect(Ref<U>& l) { check<T>(l.index); }

  template <class T, class N, class F>
  void each(std::vector<T>& v, N, size_t, F&& f) {
    for (T& e : v) f(e);
  }

 private:
  template <class T>
  void check(int32_t index) const {
    if (index == -1) return;
    if (index < 0 || static_cast<size_t>(index) >= blocks_.size())
      throw FormatError(fmt::format("link to block {} is out of range ({} blocks)", index, blocks_.size()));
    const Block* target = blocks_[static_cast<size_t>(index)].get();
    if (!dynamic_cast<const T*>(target))
      throw FormatError(
          fmt::format("link to block {} ({}) where a {} is expected", index, target->type(), T::kTypeName));
  }

  const std::vector<std::unique_ptr<Block>>& blocks_;
  std::vector<std::vector<int32_t>> down_;
  size_t current_ = 0;
};

}  // namespace lx::nif
