#include "core/excerpt.hpp"

#include <gtest/gtest.h>

#include <string>

#include "core/errors.hpp"
#include "core/format.hpp"

namespace laylearn {
namespace {

TEST(Excerpt, ShortPrintableTextIsQuotedWhole) {
  EXPECT_EQ(excerpt("step_size"), "step_size");
  EXPECT_EQ(excerpt("Bahn für Ä"), "Bahn für Ä");  // UTF-8 is kept
  EXPECT_TRUE(quotes_whole("mm/s"));
  EXPECT_EQ(quote_input("x"), "'x'");
}

TEST(Excerpt, LongTextIsCutAfterEightyCharactersAndControlsAreEscaped) {
  const std::string long_text(500, 'a');
  EXPECT_EQ(excerpt(long_text), std::string(80, 'a') + "...");
  EXPECT_FALSE(quotes_whole(long_text));
  EXPECT_EQ(excerpt("a\nb\tc\r\x1b[31m"), "a\\nb\\tc\\r\\x1b[31m");
  // An escape counts as one character; the cut never splits one.
  EXPECT_EQ(excerpt("\n\n\n", 2), "\\n\\n...");
  // Bytes that are not UTF-8 (a lone continuation byte, an overlong encoding, a cut sequence).
  EXPECT_EQ(excerpt("\x80x\xc0\xafy\xe2\x82"), "\\x80x\\xc0\\xafy\\xe2\\x82");
  EXPECT_EQ(first_invalid_utf8("ok \xc3\xa4 \xff"), 6u);
  EXPECT_EQ(first_invalid_utf8("ok \xc3\xa4"), std::string::npos);
}

TEST(Excerpt, AJsonLibraryMessageKeepsItsStartAndCutsTheInputItQuotes) {
  const std::string secret(300, 's');
  const std::string what =
      "[json.exception.parse_error.101] parse error at line 1, column 301: syntax error while "
      "parsing value - invalid literal; last read: '" + secret + "'";
  const std::string text = json_error_text(what);
  EXPECT_EQ(text.find("[json.exception.parse_error.101] parse error at line 1, column 301"), 0u);
  EXPECT_NE(text.find("last read: '" + std::string(40, 's') + "...'"), std::string::npos) << text;
  EXPECT_EQ(text.find(std::string(41, 's')), std::string::npos) << text;
}

TEST(Excerpt, AnInputErrorNeverCarriesAWholeValue) {
  // The last guard: whatever a caller passes, the message is bounded and has no raw newline.
  const std::string file_content = "line one\n" + std::string(5000, 'x') + "\nline three\n";
  const InputError e("c.yaml", "key", "a number", file_content, 3);
  const std::string what = e.what();
  EXPECT_LT(what.size(), 800u);
  EXPECT_EQ(what.find('\n'), std::string::npos);
  EXPECT_EQ(what.find("line three"), std::string::npos);
  EXPECT_EQ(what.find("c.yaml:4: key 'key': expected a number, found line one\\nxxx"), 0u) << what;
  EXPECT_LT(std::string(InputError(std::string(10000, 'm')).what()).size(), 2100u);
}

TEST(Excerpt, AnInputErrorsComplaintIsItsMessageWithoutThePlace) {
  const InputError e("/tmp/a.yaml", "policy.x", "one of the keys {a, b}", "the unknown key 'x'", 1);
  EXPECT_STREQ(e.what(),
               "/tmp/a.yaml:2: key 'policy.x': expected one of the keys {a, b}, found the unknown "
               "key 'x'");
  EXPECT_EQ(e.complaint(),
            "key 'policy.x': expected one of the keys {a, b}, found the unknown key 'x'");
  EXPECT_EQ(InputError("", "", "a file", "nothing").complaint(), "expected a file, found nothing");
  EXPECT_EQ(InputError("cannot open x.yaml").complaint(), "cannot open x.yaml");
}

TEST(MarkdownText, HtmlAndMarkdownMarksAreEscapedAndPlainNamesKept) {
  EXPECT_EQ(markdown_text("gait_A mm/s x-1.5"), "gait_A mm/s x-1.5");
  EXPECT_EQ(markdown_text("<script>alert(1)</script>"), "&lt;script&gt;alert(1)&lt;/script&gt;");
  EXPECT_EQ(markdown_text("a|b*c`d[e](f)#g~h\\i&j"), "a\\|b\\*c\\`d\\[e\\](f)\\#g\\~h\\\\i&amp;j");
  EXPECT_EQ(markdown_text("_lead trail_ in_side"), "\\_lead trail\\_ in_side");
  EXPECT_EQ(markdown_text("two\nlines\r"), "two lines ");
  EXPECT_EQ(markdown_code("policy_gradient"), "`policy_gradient`");
  EXPECT_EQ(markdown_code("a`b"), "a\\`b");
}

TEST(PlainFolderName, OnlyPlainNamesPass) {
  for (const char* ok : {"bottom", "gait_A", "layer-2", "v1.5", "x"}) {
    EXPECT_TRUE(is_plain_folder_name(ok)) << ok;
  }
  for (const std::string& bad : {std::string(""), std::string("."), std::string(".."),
                                std::string("../../x"), std::string("a/b"), std::string("a\\b"),
                                std::string("a\x01"), std::string("a b"), std::string("<b>"),
                                std::string("f\xc3\xbcr"), std::string(65, 'a')}) {
    EXPECT_FALSE(is_plain_folder_name(bad)) << bad;
  }
}

}  // namespace
}  // namespace laylearn
