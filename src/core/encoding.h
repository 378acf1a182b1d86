// Text in plugins is bytes in the game's code page; JSON and terminals want
// UTF-8. Conversion goes through the C library's iconv.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace lx {

enum class CodePage { Win1250, Win1251, Win1252 };

// "win1252" (also "1252", "cp1252", "windows-1252"); nullopt when unknown.
std::optional<CodePage> parse_code_page(std::string_view name);
std::string_view code_page_name(CodePage cp);  // "win1252"

// Bytes in cp to UTF-8. Bytes that the code page leaves undefined become
// U+FFFD rather than an error: a description must never stop a dump.
std::string to_utf8(std::string_view bytes, CodePage cp = CodePage::Win1252);
// UTF-8 to cp; characters the code page lacks become '?'.
std::string from_utf8(std::string_view utf8, CodePage cp = CodePage::Win1252);

}  // namespace lx
