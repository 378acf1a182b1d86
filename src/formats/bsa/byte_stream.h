// An std::istream over bytes that already sit in memory (an archive entry
// inside a mapped file): no copy, seekable both ways. The stream shares
// ownership of whatever holds the bytes, so it stays valid after the
// archive object that handed it out is gone.
#pragma once

#include <istream>
#include <memory>
#include <streambuf>

#include "core/byte_reader.h"

namespace lx::bsa {

class ByteStreamBuf : public std::streambuf {
 public:
  explicit ByteStreamBuf(Bytes bytes);

 protected:
  pos_type seekoff(off_type off, std::ios_base::seekdir dir, std::ios_base::openmode which) override;
  pos_type seekpos(pos_type pos, std::ios_base::openmode which) override;
  std::streamsize showmanyc() override;
  std::streamsize xsgetn(char_type* s, std::streamsize n) override;
};

namespace detail {
struct ByteStreamBufHolder {
  ByteStreamBuf buf;
  explicit ByteStreamBufHolder(Bytes b) : buf(b) {}
};
}  // namespace detail

// The holder base comes first so the buffer exists before std::istream's
// constructor is handed a pointer to it.
class ByteStream : private detail::ByteStreamBufHolder, public std::istream {
 public:
  ByteStream(Bytes bytes, std::shared_ptr<const void> owner);

 private:
  std::shared_ptr<const void> owner_;
};

// A stream over `bytes`, keeping `owner` alive for as long as it is used.
std::unique_ptr<std::istream> make_stream(Bytes bytes, std::shared_ptr<const void> owner);

}  // namespace lx::bsa
