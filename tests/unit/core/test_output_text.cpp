// CSV fields and file-name tokens (sk/core/output_text.hpp). Truth: RFC 4180 §2.5–2.7 (a field with
// a comma, a double quote or a line break is enclosed in double quotes, an inner double quote is
// doubled), and the portable file-name character set of POSIX.1-2017 §3.282 less '.', by hand.
#include <gtest/gtest.h>

#include "sk/core/output_text.hpp"

namespace sk {
namespace {

TEST(OutputText, CsvFieldQuotesOnlyWhatRfc4180Requires) {
  EXPECT_EQ(csv_field("INTELSAT 10-02"), "INTELSAT 10-02");
  EXPECT_EQ(csv_field(""), "");
  EXPECT_EQ(csv_field("a,b"), "\"a,b\"");
  EXPECT_EQ(csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csv_field("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(csv_field("cr\r"), "\"cr\r\"");
}

TEST(OutputText, FileNameTokenKeepsThePortableCharacters) {
  EXPECT_EQ(file_name_token("2023-001A_b9"), "2023-001A_b9");
  EXPECT_EQ(file_name_token("../etc/passwd"), "___etc_passwd");
  EXPECT_EQ(file_name_token("A B\xc3\xa9"), "A_B__");  // each byte of a multi-byte character
  EXPECT_EQ(file_name_token(""), "object");
  EXPECT_EQ(file_name_token("", 40, "sat"), "sat");
  EXPECT_EQ(file_name_token(std::string(100, 'x')).size(), 40u);
  EXPECT_EQ(file_name_token("abcdef", 3), "abc");
}

}  // namespace
}  // namespace sk
