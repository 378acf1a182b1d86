// Writing the sample's plugins: a PluginWriter that counts what it writes,
// per record type, for the manifest.
#pragma once

#include <cstdint>
#include <map>
#include <vector>

#include "formats/esm/object.h"
#include "formats/esm/plugin_writer.h"

namespace lx::sample {

class CountingWriter {
 public:
  explicit CountingWriter(const esm::Header& h) : w_(h) {}

  template <class T>
  void add(const T& record) {
    w_.add(record);
    ++counts_[type_of(record)];
  }
  template <class T>
  void add_all(const std::vector<T>& records) {
    for (const T& r : records) add(r);
  }
  const std::map<esm::FourCC, size_t>& counts() const { return counts_; }
  std::vector<uint8_t> finish() { return w_.finish(); }

 private:
  static esm::FourCC type_of(const esm::Object& o) { return o.type; }
  template <class T>
  static esm::FourCC type_of(const T&) {
    return T::kType;
  }

  esm::PluginWriter w_;
  std::map<esm::FourCC, size_t> counts_;
};

}  // namespace lx::sample
