// UTF-8 validation of input text: every reader of a text file (YAML, URDF) refuses bytes that are not UTF-8 rather
// than passing them through into names and values.
#pragma once

#include <algorithm>
#include <cstdio>
#include <string>

#include "gaittune/common/error.hpp"

namespace gaittune {

// The offset of the first byte of text that does not start a valid UTF-8 sequence (or is NUL), -1 if there is none.
// Overlong forms, UTF-16 surrogates and code points past U+10FFFF are not UTF-8 (RFC 3629).
inline long long firstInvalidUtf8(const std::string& text) {
  const auto* s = reinterpret_cast<const unsigned char*>(text.data());
  const size_t n = text.size();
  for (size_t i = 0; i < n;) {
    const unsigned char c = s[i];
    if (c == 0) return static_cast<long long>(i);
    if (c < 0x80) {
      ++i;
      continue;
    }
    int len = 0;
    unsigned cp = 0;
    if (c >= 0xC2 && c <= 0xDF)
      len = 2, cp = c & 0x1F;
    else if (c >= 0xE0 && c <= 0xEF)
      len = 3, cp = c & 0x0F;
    else if (c >= 0xF0 && c <= 0xF4)
      len = 4, cp = c & 0x07;
    else
      return static_cast<long long>(i);
    if (i + len > n) return static_cast<long long>(i);
    for (int k = 1; k < len; ++k) {
      if ((s[i + k] & 0xC0) != 0x80) return static_cast<long long>(i);
      cp = (cp << 6) | (s[i + k] & 0x3F);
    }
    if ((len == 3 && cp < 0x800) || (len == 4 && (cp < 0x10000 || cp > 0x10FFFF)) || (cp >= 0xD800 && cp <= 0xDFFF))
      return static_cast<long long>(i);
    i += len;
  }
  return -1;
}

// Throws InputError(file, "line L, column C", "UTF-8 text ...") at the first invalid byte of text.
inline void requireUtf8(const std::string& text, const std::string& file) {
  const long long bad = firstInvalidUtf8(text);
  if (bad < 0) return;
  const long long line = 1 + std::count(text.begin(), text.begin() + bad, '\n');
  const size_t nl = bad > 0 ? text.rfind('\n', bad - 1) : std::string::npos;
  const long long column = nl == std::string::npos ? bad + 1 : bad - static_cast<long long>(nl);
  char hex[8];
  std::snprintf(hex, sizeof hex, "0x%02X", static_cast<unsigned char>(text[bad]));
  throw InputError(file, "line " + std::to_string(line) + ", column " + std::to_string(column),
                   std::string("UTF-8 text (byte ") + hex + " is not; save the file as UTF-8)");
}

}  // namespace gaittune
