#include "core/encoding.h"

#include <iconv.h>

#include <array>
#include <cerrno>
#include <mutex>

#include "core/error.h"
#include "core/strings.h"

namespace lx {

std::optional<CodePage> parse_code_page(std::string_view name) {
  std::string n = to_lower(name);
  for (std::string_view prefix : {"windows-", "win", "cp"})
    if (n.starts_with(prefix)) n = n.substr(prefix.size());
  if (n == "1250") return CodePage::Win1250;
  if (n == "1251") return CodePage::Win1251;
  if (n == "1252") return CodePage::Win1252;
  return std::nullopt;
}

std::string_view code_page_name(CodePage cp) {
  switch (cp) {
    case CodePage::Win1250: return "win1250";
    case CodePage::Win1251: return "win1251";
    case CodePage::Win1252: return "win1252";
  }
  return "win1252";
}

namespace {

const char* iconv_name(CodePage cp) {
  switch (cp) {
    case CodePage::Win1250: return "CP1250";
    case CodePage::Win1251: return "CP1251";
    case CodePage::Win1252: return "CP1252";
  }
  return "CP1252";
}

// One byte at a time through iconv, cached per code page: the upper half of
// a single-byte code page is 128 entries, so a table is both simplest and
// fastest, and iconv stays the authority on what each byte means.
struct Table {
  std::array<std::string, 256> to_utf8;
};

const Table& table(CodePage cp) {
  static std::array<Table, 3> tables;
  static std::array<std::once_flag, 3> once;
  int i = static_cast<int>(cp);
  std::call_once(once[i], [&] {
    Table& t = tables[i];
    iconv_t cd = iconv_open("UTF-8", iconv_name(cp));
    for (int b = 0; b < 256; ++b) {
      if (b < 0x80) {
        t.to_utf8[b] = std::string(1, static_cast<char>(b));
        continue;
      }
      char in = static_cast<char>(b);
      char out[8];
      char* ip = &in;
      char* op = out;
      size_t il = 1, ol = sizeof out;
      if (cd != reinterpret_cast<iconv_t>(-1) && iconv(cd, &ip, &il, &op, &ol) != static_cast<size_t>(-1))
        t.to_utf8[b] = std::string(out, op);
      else
        t.to_utf8[b] = "\xEF\xBF\xBD";
      if (cd != reinterpret_cast<iconv_t>(-1)) iconv(cd, nullptr, nullptr, nullptr, nullptr);
    }
    if (cd != reinterpret_cast<iconv_t>(-1)) iconv_close(cd);
  });
  return tables[i];
}

}  // namespace

std::string to_utf8(std::string_view bytes, CodePage cp) {
  const Table& t = table(cp);
  std::string out;
  out.reserve(bytes.size());
  for (unsigned char c : bytes) {
    if (c < 0x80)
      out.push_back(static_cast<char>(c));
    else
      out += t.to_utf8[c];
  }
  return out;
}

std::string from_utf8(std::string_view utf8, CodePage cp) {
  const Table& t = table(cp);
  std::string out;
  out.reserve(utf8.size());
  size_t i = 0;
  while (i < utf8.size()) {
    unsigned char c = static_cast<unsigned char>(utf8[i]);
    if (c < 0x80) {
      out.push_back(static_cast<char>(c));
      ++i;
      continue;
    }
    size_t len = (c >= 0xF0) ? 4 : (c >= 0xE0) ? 3 : (c >= 0xC0) ? 2 : 1;
    std::string_view seq = utf8.substr(i, len);
    char found = '?';
    for (int b = 0x80; b < 256; ++b)
      if (t.to_utf8[b] == seq) {
        found = static_cast<char>(b);
        break;
      }
    out.push_back(found);
    i += len;
  }
  return out;
}

}  // namespace lx
