#include <yaml-cpp/emitterstyle.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/mark.h>

#include <chord/app/plain_yaml_scanner.hpp>

namespace chord {
namespace {

// yaml-cpp's scanner matches every character against small regular expressions (about 1 s
// for a run file of 10^5 members, most of its reading). This reader goes through the same
// text once, byte by byte. What it accepts (anything else: `Outside`, and yaml-cpp reads):
// - a root block map from column 0; keys [A-Za-z0-9_][A-Za-z0-9_.+-]* followed by ": " or
//   ":" at the end of the line;
// - a key's value on its line (a plain scalar to the end of the line or a comment, or a
//   flow collection), or on the following lines, indented more (a block map or a block
//   sequence), or nothing;
// - block sequences "- item" (a plain scalar, a flow collection, or a compact map "- key: v"
//   continued at the column of its key), indented more than their key;
// - flow sequences and maps of plain scalars and flow collections, without trailing commas or
//   empty values, on one line or continued on the next lines, indented more than the block
//   they are in, where a blank may stand (after '[', '{' or ',', after an item, not after a
//   key's ':'; no comments, no blank lines inside);
// - plain scalars of printable ASCII without brackets, '\\', ':' or '#', not starting with an
//   indicator; block scalars may hold ',', quotes and the other indicators (& * ! | > ` @ %)
//   after their first character (a title "Lee's frame, 5 % damping"), flow scalars may not;
// - comments (" #" to the end of the line) and blank lines; no tabs, no CR, no "---".
// Marks are yaml-cpp's: a scalar at its first character, a flow collection at its bracket,
// a block sequence at its first '-', a block map at its first key.

struct Outside {};

constexpr int max_depth = 200;   // yaml-cpp refuses deep nesting itself
constexpr long max_key = 256;    // yaml-cpp limits implicit keys to 1024 characters
const std::string no_tag = "?";  // the non-specific tag of a plain scalar

bool is_word(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

bool is_null_text(const std::string& s) {  // yaml-cpp's IsNullString
  return s.empty() || s == "~" || s == "null" || s == "Null" || s == "NULL";
}

class Scanner {
 public:
  Scanner(const std::string& text, YAML::EventHandler& handler)
      : text_(text), end_(text.size()), handler_(handler) {}

  void document() {
    next_content();
    if (pos_ >= end_ || column() != 0) throw Outside{};
    handler_.OnDocumentStart(mark());
    block_map(0, 0);
    if (pos_ < end_) throw Outside{};
    handler_.OnDocumentEnd();
  }

 private:
  char at(std::size_t p) const { return p < end_ ? text_[p] : '\0'; }
  int column() const { return static_cast<int>(pos_ - line_start_); }
  YAML::Mark mark() const {
    YAML::Mark m;
    m.pos = static_cast<int>(pos_);
    m.line = line_;
    m.column = column();
    return m;
  }
  void new_line() {
    ++pos_;
    ++line_;
    line_start_ = pos_;
  }

  /// Past blanks, comments and line ends to the next content (or the end of the text).
  void next_content() {
    while (pos_ < end_) {
      const char c = text_[pos_];
      if (c == ' ') {
        ++pos_;
      } else if (c == '\n') {
        new_line();
      } else if (c == '#') {
        if (pos_ > line_start_ && text_[pos_ - 1] != ' ') throw Outside{};
        while (pos_ < end_ && text_[pos_] != '\n') ++pos_;
      } else if (c == '\t' || c == '\r') {
        throw Outside{};
      } else {
        return;
      }
    }
  }

  /// After a value: blanks and an optional comment, then the line's end.
  void end_of_line() {
    const std::size_t from = pos_;
    while (at(pos_) == ' ') ++pos_;
    if (at(pos_) == '#') {
      // A comment after a blank: a block scalar stops there, its blanks taken.
      if (pos_ == from && (pos_ == 0 || text_[pos_ - 1] != ' ')) throw Outside{};
      while (pos_ < end_ && text_[pos_] != '\n') ++pos_;
    }
    if (pos_ >= end_) return;
    if (text_[pos_] != '\n') throw Outside{};
    new_line();
  }

  /// Length of a key at pos_ followed by ": " or ":" at a line's end (0: not a key).
  std::size_t key_length() const {
    if (!is_word(at(pos_))) return 0;
    std::size_t p = pos_ + 1;
    while (is_word(at(p)) || at(p) == '.' || at(p) == '-' || at(p) == '+') ++p;
    if (at(p) != ':' || p - pos_ > max_key) return 0;
    const char after = at(p + 1);
    return after == ' ' || after == '\n' || after == '\0' ? p - pos_ : 0;
  }

  void scalar_event(const YAML::Mark& m, std::string text) {
    if (is_null_text(text))
      handler_.OnNull(m, YAML::NullAnchor);
    else
      handler_.OnScalar(m, no_tag, YAML::NullAnchor, text);
  }

  /// A key (key_length() > 0) and its ':'.
  void key(std::size_t length) {
    scalar_event(mark(), text_.substr(pos_, length));
    pos_ += length + 1;
  }

  bool starts_scalar(char c, char next) const {
    if (is_word(c) || c == '.' || c == '+' || c == '/' || c == '(' || c == '~') return true;
    return c == '-' && next != ' ' && next != '\n' && next != '\0' && next != ',' && next != ']' &&
           next != '}';
  }

  /// A plain scalar in block context: to the line's end or a comment.
  void block_scalar() {
    if (!starts_scalar(at(pos_), at(pos_ + 1))) throw Outside{};
    const YAML::Mark m = mark();
    const std::size_t from = pos_;
    std::size_t last = pos_;  // one past the last non-blank
    while (pos_ < end_) {
      const char c = text_[pos_];
      if (c == '\n') break;
      if (c == '#' && text_[pos_ - 1] == ' ') break;
      // Indicators after the first character (starts_scalar) are plain text in a block
      // scalar: a title "Lee's frame, 5 % damping", a glob "records/*.AT2".
      if (c < 0x20 || c > 0x7e || c == ':' || c == '#' || c == '[' || c == ']' || c == '{' ||
          c == '}' || c == '\\')
        throw Outside{};
      ++pos_;
      if (c != ' ') last = pos_;
    }
    scalar_event(m, text_.substr(from, last - from));
  }

  /// A plain scalar in flow context: to ',', ']', '}' or the line's end (where the next
  /// line must go on with one of those: flow_blanks, not a multi-line scalar).
  void flow_scalar() {
    if (!starts_scalar(at(pos_), at(pos_ + 1))) throw Outside{};
    const YAML::Mark m = mark();
    const std::size_t from = pos_;
    std::size_t last = pos_;
    while (true) {
      const char c = at(pos_);
      if (c == ',' || c == ']' || c == '}' || c == '\n') break;
      if (c < 0x20 || c > 0x7e || c == ':' || c == '#' || c == '"' || c == '\'' || c == '[' ||
          c == '{' || c == '&' || c == '*' || c == '!' || c == '|' || c == '>' || c == '`' ||
          c == '@' || c == '%' || c == '\\' || c == '?')
        throw Outside{};  // the text's end too
      ++pos_;
      if (c != ' ') last = pos_;
    }
    scalar_event(m, text_.substr(from, last - from));
  }

  /// Blanks where a flow collection may break its line: then the line's end and the next
  /// line's indentation, which must be more than the block's (`flow_indent_`).
  void flow_blanks() {
    while (true) {
      while (at(pos_) == ' ') ++pos_;
      if (at(pos_) != '\n') return;
      new_line();
      while (at(pos_) == ' ') ++pos_;
      if (column() <= flow_indent_ || at(pos_) == '\n') throw Outside{};
    }
  }

  /// Blanks between a flow map's key and its value (on the key's line).
  void key_blanks() {
    while (at(pos_) == ' ') ++pos_;
  }

  void flow_node(int depth) {
    const char c = at(pos_);
    if (c == '[')
      flow_sequence(depth + 1);
    else if (c == '{')
      flow_map(depth + 1);
    else
      flow_scalar();
  }

  void flow_sequence(int depth) {
    if (depth > max_depth) throw Outside{};
    handler_.OnSequenceStart(mark(), no_tag, YAML::NullAnchor, YAML::EmitterStyle::Flow);
    ++pos_;
    flow_blanks();
    if (at(pos_) != ']') {
      while (true) {
        flow_node(depth);
        flow_blanks();
        if (at(pos_) == ']') break;
        if (at(pos_) != ',') throw Outside{};
        ++pos_;
        flow_blanks();
        if (at(pos_) == ']') throw Outside{};  // a trailing comma
      }
    }
    ++pos_;
    handler_.OnSequenceEnd();
  }

  void flow_map(int depth) {
    if (depth > max_depth) throw Outside{};
    handler_.OnMapStart(mark(), no_tag, YAML::NullAnchor, YAML::EmitterStyle::Flow);
    ++pos_;
    flow_blanks();
    if (at(pos_) != '}') {
      while (true) {
        const std::size_t length = key_length();
        if (length == 0 || at(pos_ + length + 1) != ' ') throw Outside{};
        key(length);
        key_blanks();
        const char c = at(pos_);
        if (c == ',' || c == '}') throw Outside{};  // an empty value
        flow_node(depth);
        flow_blanks();
        if (at(pos_) == '}') break;
        if (at(pos_) != ',') throw Outside{};
        ++pos_;
        flow_blanks();
        if (at(pos_) == '}') throw Outside{};
      }
    }
    ++pos_;
    handler_.OnMapEnd();
  }

  /// A value on the line of its key or '-': a flow collection or a plain scalar; then the
  /// next content, which must not be indented more than `indent` (no continuation lines).
  void inline_value(int indent, int depth) {
    const char c = at(pos_);
    flow_indent_ = indent;
    if (c == '[' || c == '{')
      flow_node(depth);
    else
      block_scalar();
    end_of_line();
    next_content();
    if (pos_ < end_ && column() > indent) throw Outside{};
  }

  /// A block map whose first key is at pos_, at column `indent`.
  void block_map(int indent, int depth) {
    if (depth > max_depth) throw Outside{};
    handler_.OnMapStart(mark(), no_tag, YAML::NullAnchor, YAML::EmitterStyle::Block);
    while (true) {
      const std::size_t length = key_length();
      if (length == 0) throw Outside{};
      const YAML::Mark key_mark = mark();
      key(length);
      while (at(pos_) == ' ') ++pos_;
      const char c = at(pos_);
      if (c == '#' || c == '\n' || c == '\0') {
        end_of_line();
        next_content();
        if (pos_ < end_ && column() > indent) {
          block_node(column(), depth + 1);
        } else {
          if (pos_ < end_ && column() == indent && at(pos_) == '-') throw Outside{};
          handler_.OnNull(key_mark, YAML::NullAnchor);
        }
      } else if (c == '-' && (at(pos_ + 1) == ' ' || at(pos_ + 1) == '\n')) {
        throw Outside{};
      } else {
        inline_value(indent, depth + 1);
      }
      if (pos_ >= end_ || column() < indent) break;
      if (column() > indent) throw Outside{};
    }
    handler_.OnMapEnd();
  }

  /// A block node on its own lines at column `indent`: a block sequence or a block map.
  void block_node(int indent, int depth) {
    if (at(pos_) == '-' && at(pos_ + 1) == ' ')
      block_sequence(indent, depth);
    else if (key_length() > 0)
      block_map(indent, depth);
    else
      throw Outside{};
  }

  void block_sequence(int indent, int depth) {
    if (depth > max_depth) throw Outside{};
    handler_.OnSequenceStart(mark(), no_tag, YAML::NullAnchor, YAML::EmitterStyle::Block);
    while (true) {
      if (at(pos_) != '-' || at(pos_ + 1) != ' ') throw Outside{};
      pos_ += 2;
      while (at(pos_) == ' ') ++pos_;
      const char c = at(pos_);
      if (c == '#' || c == '\n' || c == '\0' || c == '-') throw Outside{};
      if (key_length() > 0)
        block_map(column(), depth + 1);  // a compact map, continued at its key's column
      else
        inline_value(indent, depth + 1);
      if (pos_ >= end_ || column() < indent) break;
      if (column() > indent) throw Outside{};
    }
    handler_.OnSequenceEnd();
  }

  const std::string& text_;
  std::size_t end_;
  YAML::EventHandler& handler_;
  std::size_t pos_ = 0;
  std::size_t line_start_ = 0;
  int line_ = 0;
  int flow_indent_ = 0;  ///< the column of the block a flow collection is in
};

}  // namespace

bool scan_plain_yaml(const std::string& text, YAML::EventHandler& handler) {
  try {
    Scanner(text, handler).document();
    return true;
  } catch (const Outside&) {
    return false;
  }
}

}  // namespace chord
