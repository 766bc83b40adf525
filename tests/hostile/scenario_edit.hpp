// What the hostile scenario tests share: an example scenario read as text, edited at one place,
// and the check that the scenario reader refuses the edit with the file, the line of the key and
// the key's dotted name (house rule 4), before any run.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>

#include "sk/core/error.hpp"
#include "sk/io/scenario.hpp"

namespace sk::hostile {

// The text of examples/<name>.
inline std::string example_text(const std::string& name) {
  std::ifstream in(std::string(SK_SOURCE_DIR) + "/examples/" + name);
  EXPECT_TRUE(in.good()) << name;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// `text` with the first `from` replaced by `to` (a test failure when `from` is not there).
inline std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  return pos == std::string::npos ? text : text.replace(pos, from.size(), to);
}

// 1-based line of the first `needle` in `text`.
inline int line_of(const std::string& text, const std::string& needle) {
  const auto pos = text.find(needle);
  EXPECT_NE(pos, std::string::npos) << needle;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(std::min(pos, text.size())), '\n'));
}

// How a refusal is checked: the message contains `part`, or (exact) equals it.
enum class MessageCheck { contains, exact };

// parse_scenario(text, "bad.toml", base) must throw InputError naming "bad.toml", `key` and, when
// `needle` is given, the line of its first occurrence.
inline void expect_scenario_refused(const std::string& text, const std::string& key, const std::string& needle,
                                    const std::string& part, const std::string& base = "",
                                    MessageCheck check = MessageCheck::contains) {
  try {
    (void)io::parse_scenario(text, "bad.toml", base);
    ADD_FAILURE() << "accepted (key " << key << ")";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "bad.toml") << e.what();
    EXPECT_EQ(e.key(), key) << e.what();
    if (!needle.empty()) {
      EXPECT_EQ(e.line(), line_of(text, needle)) << e.what();
    }
    if (check == MessageCheck::exact) {
      EXPECT_EQ(e.message(), part) << e.what();
    } else {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  }
}

}  // namespace sk::hostile
