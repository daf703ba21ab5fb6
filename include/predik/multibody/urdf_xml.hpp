#pragma once
/// \file
/// A small XML reader for the URDF pre-validation of `urdf.hpp`: it builds an
/// element tree in document order and records the line of every element, so
/// that error messages can say "file:line: joint 'x': ...". It checks
/// well-formedness (matching tags, quoted attributes, no duplicate attribute,
/// one root element) and decodes the five predefined entities and character
/// references in attribute values. Text content is skipped (URDF keeps its data
/// in attributes). DTDs are skipped, not interpreted.
///
/// It depends on nothing but the standard library, so `predik-urdf` needs no
/// link dependency beyond urdfdom itself.

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace predik::detail {

/// One XML element: its name, the line of its '<', attributes in document order
/// and child elements in document order.
struct XmlElement {
  std::string name;
  int line = 0;
  std::vector<std::pair<std::string, std::string>> attributes;
  std::vector<XmlElement> children;

  /// The attribute's value, or nullptr when absent.
  const std::string* attribute(std::string_view key) const {
    for (const auto& a : attributes)
      if (a.first == key) return &a.second;
    return nullptr;
  }
  /// The first child element called `child_name`, or nullptr.
  const XmlElement* child(std::string_view child_name) const {
    for (const auto& c : children)
      if (c.name == child_name) return &c;
    return nullptr;
  }
};

/// Thrown by parse_xml with the line of the defect and a one-line reason.
struct XmlSyntaxError : std::runtime_error {
  int line;
  XmlSyntaxError(int line_number, const std::string& what) : std::runtime_error(what), line(line_number) {}
};

class XmlReader {
 public:
  explicit XmlReader(std::string_view text) : s_(text) {}

  /// Parses the whole document and returns its root element.
  XmlElement parse_document() {
    if (s_.substr(0, 3) == "\xEF\xBB\xBF") pos_ = 3;  // UTF-8 byte order mark
    skip_misc(true);
    if (at_end()) fail("no root element");
    if (peek() != '<') fail("text before the root element");
    XmlElement root;
    parse_element(root, 0);
    skip_misc(false);
    if (!at_end()) fail(std::string("content after the root element '") + root.name + "'");
    return root;
  }

 private:
  static constexpr int max_depth = 256;

  bool at_end() const { return pos_ >= s_.size(); }
  char peek(std::size_t ahead = 0) const { return pos_ + ahead < s_.size() ? s_[pos_ + ahead] : '\0'; }
  bool starts_with(std::string_view t) const { return s_.substr(pos_, t.size()) == t; }
  void advance(std::size_t n = 1) {
    for (std::size_t i = 0; i < n && pos_ < s_.size(); ++i, ++pos_)
      if (s_[pos_] == '\n') ++line_;
  }
  [[noreturn]] void fail(const std::string& why) const { throw XmlSyntaxError(line_, why); }

  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
  static bool is_name_start(char c) {
    const auto u = static_cast<unsigned char>(c);
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_' || c == ':' || u >= 0x80;
  }
  static bool is_name_char(char c) { return is_name_start(c) || (c >= '0' && c <= '9') || c == '-' || c == '.'; }
  void skip_space() {
    while (!at_end() && is_space(peek())) advance();
  }

  /// Skips to just after `terminator`; fails naming `what` if it never comes.
  void skip_past(std::string_view terminator, const char* what) {
    const int start_line = line_;
    const std::size_t found = s_.find(terminator, pos_);
    if (found == std::string_view::npos) {
      line_ = start_line;
      fail(std::string("unterminated ") + what);
    }
    advance(found + terminator.size() - pos_);
  }

  void skip_comment() {
    advance(4);  // "<!--"
    skip_past("-->", "comment '<!--'");
  }

  void skip_doctype() {
    const int start_line = line_;
    advance(9);  // "<!DOCTYPE"
    int bracket = 0;
    while (!at_end()) {
      const char c = peek();
      if (c == '[')
        ++bracket;
      else if (c == ']')
        --bracket;
      else if (c == '>' && bracket <= 0) {
        advance();
        return;
      }
      advance();
    }
    line_ = start_line;
    fail("unterminated <!DOCTYPE");
  }

  /// Whitespace, comments, processing instructions (and a DOCTYPE in the prolog).
  void skip_misc(bool prolog) {
    for (;;) {
      skip_space();
      if (starts_with("<!--"))
        skip_comment();
      else if (starts_with("<?"))
        skip_past("?>", "processing instruction '<?'");
      else if (prolog && starts_with("<!DOCTYPE"))
        skip_doctype();
      else
        return;
    }
  }

  std::string parse_name(const char* what) {
    if (at_end() || !is_name_start(peek())) fail(std::string("expected ") + what);
    const std::size_t start = pos_;
    while (!at_end() && is_name_char(peek())) advance();
    return std::string(s_.substr(start, pos_ - start));
  }

  static void append_utf8(std::string& out, std::uint32_t cp) {
    if (cp < 0x80) {
      out += static_cast<char>(cp);
    } else if (cp < 0x800) {
      out += static_cast<char>(0xC0 | (cp >> 6));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
      out += static_cast<char>(0xE0 | (cp >> 12));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    } else {
      out += static_cast<char>(0xF0 | (cp >> 18));
      out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    }
  }

  /// Decodes one entity starting at '&' and appends it to out.
  void parse_entity(std::string& out) {
    const std::size_t semi = s_.find(';', pos_);
    if (semi == std::string_view::npos || semi - pos_ > 12) fail("malformed entity reference (a bare '&'?)");
    const std::string_view ent = s_.substr(pos_ + 1, semi - pos_ - 1);
    if (ent == "amp")
      out += '&';
    else if (ent == "lt")
      out += '<';
    else if (ent == "gt")
      out += '>';
    else if (ent == "quot")
      out += '"';
    else if (ent == "apos")
      out += '\'';
    else if (ent.size() >= 2 && ent[0] == '#') {
      const bool hex = ent[1] == 'x';
      std::uint32_t cp = 0;
      const std::string_view digits = ent.substr(hex ? 2 : 1);
      if (digits.empty()) fail("empty character reference");
      for (char c : digits) {
        int d = -1;
        if (c >= '0' && c <= '9')
          d = c - '0';
        else if (hex && c >= 'a' && c <= 'f')
          d = c - 'a' + 10;
        else if (hex && c >= 'A' && c <= 'F')
          d = c - 'A' + 10;
        if (d < 0 || cp > 0x10FFFF) fail("malformed character reference '&" + std::string(ent) + ";'");
        cp = cp * (hex ? 16u : 10u) + static_cast<std::uint32_t>(d);
      }
      if (cp == 0 || cp > 0x10FFFF) fail("invalid character reference '&" + std::string(ent) + ";'");
      append_utf8(out, cp);
    } else {
      fail("unknown entity '&" + std::string(ent) + ";'");
    }
    advance(semi + 1 - pos_);
  }

  std::string parse_attribute_value() {
    const char quote = peek();
    if (quote != '"' && quote != '\'') fail("attribute value must be quoted");
    const int start_line = line_;
    advance();
    std::string value;
    while (!at_end() && peek() != quote) {
      const char c = peek();
      if (c == '<') fail("'<' inside an attribute value");
      if (c == '&') {
        parse_entity(value);
        continue;
      }
      value += c;
      advance();
    }
    if (at_end()) {
      line_ = start_line;
      fail("unterminated attribute value");
    }
    advance();  // closing quote
    return value;
  }

  void parse_element(XmlElement& e, int depth) {
    if (depth > max_depth) fail("elements nested too deeply");
    e.line = line_;
    advance();  // '<'
    e.name = parse_name("an element name after '<'");
    for (;;) {
      const bool had_space = !at_end() && is_space(peek());
      skip_space();
      if (at_end()) fail("unterminated start tag <" + e.name);
      if (starts_with("/>")) {
        advance(2);
        return;
      }
      if (peek() == '>') {
        advance();
        break;
      }
      if (!had_space) fail("expected whitespace, '>' or '/>' in the start tag <" + e.name);
      std::string key = parse_name("an attribute name");
      skip_space();
      if (peek() != '=') fail("attribute '" + key + "' of <" + e.name + "> has no '='");
      advance();
      skip_space();
      std::string value = parse_attribute_value();
      if (e.attribute(key)) fail("duplicate attribute '" + key + "' in <" + e.name + ">");
      e.attributes.emplace_back(std::move(key), std::move(value));
    }
    // content
    for (;;) {
      if (at_end()) fail("element <" + e.name + "> (line " + std::to_string(e.line) + ") is never closed");
      const char c = peek();
      if (c != '<') {
        if (c == '&') {
          std::string ignored;
          parse_entity(ignored);
        } else {
          advance();
        }
        continue;
      }
      if (starts_with("</")) {
        advance(2);
        const std::string closing = parse_name("an element name after '</'");
        if (closing != e.name)
          fail("closing tag </" + closing + "> does not match <" + e.name + "> opened on line " +
               std::to_string(e.line));
        skip_space();
        if (peek() != '>') fail("expected '>' after </" + closing);
        advance();
        return;
      }
      if (starts_with("<!--"))
        skip_comment();
      else if (starts_with("<![CDATA["))
        skip_past("]]>", "CDATA section");
      else if (starts_with("<?"))
        skip_past("?>", "processing instruction '<?'");
      else if (starts_with("<!"))
        fail("unexpected '<!' inside <" + e.name + ">");
      else {
        e.children.emplace_back();
        parse_element(e.children.back(), depth + 1);
      }
    }
  }

  std::string_view s_;
  std::size_t pos_ = 0;
  int line_ = 1;
};

/// Parses an XML document; throws XmlSyntaxError (with its line) if malformed.
inline XmlElement parse_xml(std::string_view text) { return XmlReader(text).parse_document(); }

}  // namespace predik::detail
