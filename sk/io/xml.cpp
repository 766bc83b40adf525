#include "sk/io/xml.hpp"

#include <cctype>
#include <cstdint>

#include "sk/core/error.hpp"

namespace sk::io {

const std::string* XmlElement::attribute(std::string_view key) const {
  for (const auto& [k, v] : attributes) {
    if (k == key) return &v;
  }
  return nullptr;
}

namespace {

class Parser {
 public:
  Parser(std::string_view text, const std::string& file) : s_(text), file_(file) {}

  XmlElement document() {
    skip_misc();
    if (s_.substr(pos_, 5) == "<?xml") {
      const std::size_t end = s_.find("?>", pos_);
      if (end == std::string_view::npos) fail("", "unterminated XML declaration");
      advance_to(end + 2);
    }
    skip_misc();
    if (pos_ >= s_.size() || s_[pos_] != '<') fail("", "no root element");
    XmlElement root = element();
    skip_misc();
    if (pos_ != s_.size()) fail("", "content after the root element");
    return root;
  }

 private:
  [[noreturn]] void fail(const std::string& key, const std::string& msg) const {
    throw InputError(file_, line_, key, msg);
  }
  void advance_to(std::size_t p) {
    for (; pos_ < p && pos_ < s_.size(); ++pos_) {
      if (s_[pos_] == '\n') ++line_;
    }
  }
  void skip_space() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) advance_to(pos_ + 1);
  }
  void skip_comment() {
    const std::size_t end = s_.find("-->", pos_ + 4);
    if (end == std::string_view::npos) fail("", "unterminated comment");
    advance_to(end + 3);
  }
  void skip_misc() {
    for (;;) {
      skip_space();
      if (s_.substr(pos_, 4) == "<!--") {
        skip_comment();
      } else {
        return;
      }
    }
  }
  std::string name() {
    const std::size_t start = pos_;
    while (pos_ < s_.size()) {
      const char c = s_[pos_];
      if (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' ||
          c == ':') {
        ++pos_;
      } else {
        break;
      }
    }
    if (pos_ == start) fail("", "expected a name");
    return std::string(s_.substr(start, pos_ - start));
  }
  std::string decode(std::string_view raw, const std::string& element) {
    std::string out;
    for (std::size_t i = 0; i < raw.size(); ++i) {
      if (raw[i] != '&') {
        out += raw[i];
        continue;
      }
      const std::size_t semi = raw.find(';', i);
      if (semi == std::string_view::npos) fail(element, "unterminated character reference");
      const std::string_view ent = raw.substr(i + 1, semi - i - 1);
      if (ent == "amp") out += '&';
      else if (ent == "lt") out += '<';
      else if (ent == "gt") out += '>';
      else if (ent == "quot") out += '"';
      else if (ent == "apos") out += '\'';
      else if (!ent.empty() && ent[0] == '#') {
        std::uint32_t code = 0;
        try {
          code = static_cast<std::uint32_t>(ent.size() > 1 && ent[1] == 'x'
                                                ? std::stoul(std::string(ent.substr(2)), nullptr, 16)
                                                : std::stoul(std::string(ent.substr(1))));
        } catch (const std::exception&) {
          fail(element, "bad character reference &" + std::string(ent) + ";");
        }
        // UTF-8 encoding of the code point.
        if (code < 0x80) {
          out += static_cast<char>(code);
        } else if (code < 0x800) {
          out += static_cast<char>(0xC0 | (code >> 6));
          out += static_cast<char>(0x80 | (code & 0x3F));
        } else if (code < 0x10000) {
          out += static_cast<char>(0xE0 | (code >> 12));
          out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
          out += static_cast<char>(0x80 | (code & 0x3F));
        } else {
          out += static_cast<char>(0xF0 | (code >> 18));
          out += static_cast<char>(0x80 | ((code >> 12) & 0x3F));
          out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
          out += static_cast<char>(0x80 | (code & 0x3F));
        }
      } else {
        fail(element, "unknown entity &" + std::string(ent) + ";");
      }
      i = semi;
    }
    return out;
  }
  XmlElement element() {
    XmlElement e;
    e.line = line_;
    advance_to(pos_ + 1);  // '<'
    e.name = name();
    for (;;) {
      skip_space();
      if (pos_ >= s_.size()) fail(e.name, "unterminated start tag");
      if (s_[pos_] == '/') {
        if (s_.substr(pos_, 2) != "/>") fail(e.name, "malformed empty-element tag");
        advance_to(pos_ + 2);
        return e;
      }
      if (s_[pos_] == '>') {
        advance_to(pos_ + 1);
        break;
      }
      std::string key = name();
      skip_space();
      if (pos_ >= s_.size() || s_[pos_] != '=') fail(e.name, "attribute '" + key + "' without value");
      advance_to(pos_ + 1);
      skip_space();
      if (pos_ >= s_.size() || (s_[pos_] != '"' && s_[pos_] != '\'')) {
        fail(e.name, "attribute '" + key + "' value not quoted");
      }
      const char quote = s_[pos_];
      const std::size_t end = s_.find(quote, pos_ + 1);
      if (end == std::string_view::npos) fail(e.name, "unterminated attribute value");
      const std::string value = decode(s_.substr(pos_ + 1, end - pos_ - 1), e.name);
      if (e.attribute(key)) fail(e.name, "duplicate attribute '" + key + "'");
      e.attributes.emplace_back(std::move(key), value);
      advance_to(end + 1);
    }
    // Content: character data, child elements, comments, then the matching end tag.
    for (;;) {
      const std::size_t lt = s_.find('<', pos_);
      if (lt == std::string_view::npos) fail(e.name, "missing end tag </" + e.name + ">");
      e.text += decode(s_.substr(pos_, lt - pos_), e.name);
      advance_to(lt);
      if (s_.substr(pos_, 4) == "<!--") {
        skip_comment();
      } else if (s_.substr(pos_, 2) == "</") {
        advance_to(pos_ + 2);
        const std::string closing = name();
        if (closing != e.name) fail(e.name, "end tag </" + closing + "> does not match <" + e.name + ">");
        skip_space();
        if (pos_ >= s_.size() || s_[pos_] != '>') fail(e.name, "malformed end tag");
        advance_to(pos_ + 1);
        return e;
      } else if (s_.substr(pos_, 2) == "<!" || s_.substr(pos_, 2) == "<?") {
        fail(e.name, "CDATA, DTD and processing instructions are not supported");
      } else {
        e.children.push_back(element());
      }
    }
  }

  std::string_view s_;
  const std::string& file_;
  std::size_t pos_ = 0;
  int line_ = 1;
};

}  // namespace

XmlElement parse_xml(std::string_view text, const std::string& file) {
  return Parser(text, file).document();
}

std::string xml_escape(std::string_view text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace sk::io
