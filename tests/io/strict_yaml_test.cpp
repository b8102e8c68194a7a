// io::checkYamlText / loadYaml (io/strict_yaml.hpp): what yaml-cpp accepts and a gaittune reader must not, and what
// must still pass (ordinary anchors and aliases, the same key in different maps, UTF-8 beyond ASCII).
#include "gaittune/io/strict_yaml.hpp"

#include <gtest/gtest.h>

#include <string>

#include "gaittune/common/error.hpp"
#include "gaittune/common/utf8.hpp"

namespace gaittune::io {
namespace {

// The InputError's message for text, or "" if it is accepted.
std::string refusal(const std::string& text) {
  try {
    checkYamlText(text, "f.yaml");
    return "";
  } catch (const InputError& e) {
    return e.what();
  }
}

// An alias bomb: level k is a list of ten aliases of level k-1; `levels` levels expand to 10^(levels+1) nodes.
std::string bomb(int levels) {
  std::string t = "l0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int k = 1; k <= levels; ++k) {
    const std::string n = std::to_string(k);
    t.append("l").append(n).append(": &a").append(n).append(" [");  // not "l" + n: GCC 12's false -Wrestrict
    for (int i = 0; i < 10; ++i) {
      if (i) t += ", ";
      t += "*a";
      t += std::to_string(k - 1);
    }
    t += "]\n";
  }
  return t;
}

TEST(StrictYaml, AcceptsOrdinaryFiles) {
  EXPECT_EQ(refusal("a: 1\nb: {a: 2, c: [1, 2, {a: 3}]}\n"), "") << "the same key in different maps";
  EXPECT_EQ(refusal("base: &b {k: 1, d: 2}\nx: *b\ny: *b\n"), "") << "ordinary anchors and aliases";
  EXPECT_EQ(refusal("name: caf\xc3\xa9 \xe2\x86\x92 \xf0\x9f\x90\x95\n"), "") << "UTF-8 beyond ASCII";
  EXPECT_EQ(refusal(""), "");
  EXPECT_EQ(refusal(bomb(3)), "") << "10^4 expanded nodes is below the limit";
}

TEST(StrictYaml, RefusesARepeatedKeyNamingItsPath) {
  EXPECT_NE(refusal("a: 1\nb:\n  c: [1, {d: 1, d: 2}]\n").find("f.yaml: b.c[1].d: each key once in a map (line 3"),
            std::string::npos)
      << refusal("a: 1\nb:\n  c: [1, {d: 1, d: 2}]\n");
  EXPECT_NE(refusal("x: 1\ny: 2\nx: 3\n").find("f.yaml: x: each key once in a map (line 3 repeats the key of line 1)"),
            std::string::npos)
      << refusal("x: 1\ny: 2\nx: 3\n");
}

TEST(StrictYaml, RefusesKeysThatAreNotTextWithLineAndColumn) {
  // yaml-cpp accepts them; every reader's as<std::string>() on the key then threw a conversion error that was
  // not an InputError (exit 1, no field named). Found by fuzz/params_fuzz.cpp; fuzz/regressions/ keeps them.
  for (const char* text : {"? [a, b]\n: 1\n", "gait:\n  ? {x: 1}\n  : 1\n", "gait:\n  &k accel: 1\n  *k : 2\n"}) {
    SCOPED_TRACE(text);
    EXPECT_NE(refusal(text).find("a plain text key"), std::string::npos) << refusal(text);
    EXPECT_NE(refusal(text).find("line "), std::string::npos) << refusal(text);
  }
  EXPECT_EQ(refusal("a: &v 1\nb: *v\n<<: {c: 2}\n"), "") << "aliases as values and the merge key stay accepted";
}

TEST(StrictYaml, RefusesAliasBombsByTheirExpandedSize) {
  // 10^5 nodes at level 4 plus the levels below: just past kMaxYamlNodes; level 8 would be 10^9.
  for (int levels : {4, 8}) {
    const std::string r = refusal(bomb(levels));
    EXPECT_NE(r.find("nodes with every alias expanded"), std::string::npos) << levels << ": " << r;
    EXPECT_NE(r.find("f.yaml: line "), std::string::npos) << r;
  }
}

TEST(StrictYaml, RefusesNonUtf8WithLineAndColumn) {
  EXPECT_NE(refusal("a: 1\nb: caf\xe9\n").find("f.yaml: line 2, column 7: UTF-8 text (byte 0xE9"), std::string::npos)
      << refusal("a: 1\nb: caf\xe9\n");
  EXPECT_NE(refusal(std::string("a: \0\n", 5)).find("line 1, column 4"), std::string::npos) << "a NUL byte";
  // Overlong, surrogate, beyond U+10FFFF, truncated sequence.
  for (const char* bad : {"\xc0\xaf", "\xed\xa0\x80", "\xf4\x90\x80\x80", "\xe2\x82"})
    EXPECT_GE(firstInvalidUtf8(std::string("ok ") + bad), 3) << bad;
}

TEST(StrictYaml, RefusesSyntaxErrorsAndASecondDocument) {
  EXPECT_NE(refusal("a: [1, 2\n").find("f.yaml: line"), std::string::npos);
  EXPECT_NE(refusal("a: [1, 2\n").find("valid YAML"), std::string::npos);
  EXPECT_NE(refusal("a: 1\n---\nb: 2\n").find("one YAML document"), std::string::npos);
  EXPECT_THROW(loadYaml("a: 1\na: 2\n", "f.yaml"), InputError);
  EXPECT_EQ(loadYaml("a: 1\nb: 2\n", "f.yaml")["b"].as<int>(), 2);
}

}  // namespace
}  // namespace gaittune::io
