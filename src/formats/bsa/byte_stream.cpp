#include "formats/bsa/byte_stream.h"

#include <cstring>

namespace lx::bsa {

ByteStreamBuf::ByteStreamBuf(Bytes bytes) {
  // The get area is the whole entry; nothing ever writes through these
  // pointers (no put area, and putback only moves gptr back over equal bytes).
  char* p = const_cast<char*>(reinterpret_cast<const char*>(bytes.data()));
  setg(p, p, p + bytes.size());
}

ByteStreamBuf::pos_type ByteStreamBuf::seekoff(off_type off, std::ios_base::seekdir dir,
                                               std::ios_base::openmode which) {
  if (!(which & std::ios_base::in)) return pos_type(off_type(-1));
  off_type size = egptr() - eback();
  off_type base = dir == std::ios_base::beg ? 0 : dir == std::ios_base::cur ? gptr() - eback() : size;
  // Checked against the size before adding, so a huge offset cannot overflow.
  if ((off < 0 && -off > base) || (off > 0 && off > size - base)) return pos_type(off_type(-1));
  setg(eback(), eback() + base + off, egptr());
  return pos_type(base + off);
}

ByteStreamBuf::pos_type ByteStreamBuf::seekpos(pos_type pos, std::ios_base::openmode which) {
  return seekoff(off_type(pos), std::ios_base::beg, which);
}

std::streamsize ByteStreamBuf::showmanyc() {
  std::streamsize n = egptr() - gptr();
  return n > 0 ? n : -1;
}

std::streamsize ByteStreamBuf::xsgetn(char_type* s, std::streamsize n) {
  std::streamsize k = egptr() - gptr();
  if (n < k) k = n;
  if (k > 0) {
    std::memcpy(s, gptr(), static_cast<size_t>(k));
    // setg rather than gbump: gbump takes an int and entries may pass 2 GiB.
    setg(eback(), gptr() + k, egptr());
  }
  return k;
}

ByteStream::ByteStream(Bytes bytes, std::shared_ptr<const void> owner)
    : detail::ByteStreamBufHolder(bytes), std::istream(&buf), owner_(std::move(owner)) {}

std::unique_ptr<std::istream> make_stream(Bytes bytes, std::shared_ptr<const void> owner) {
  return std::make_unique<ByteStream>(bytes, std::move(owner));
}

}  // namespace lx::bsa
