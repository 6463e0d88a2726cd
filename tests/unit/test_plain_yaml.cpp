// The fast scanner of plain run files (kernel/app/src/plain_yaml_scanner.cpp) against
// yaml-cpp's parser: every text gives the same Value tree with the same marks, or the same
// error at the same place (issue 23).

#include <gtest/gtest.h>
#include <yaml-cpp/eventhandler.h>

#include <chord/app/plain_yaml_scanner.hpp>
#include <chord/app/yaml_reader.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using chord::Value;

namespace {

std::string mark_text(const chord::SourceMark& m) {
  return m.file + ":" + std::to_string(m.line) + ":" + std::to_string(m.column);
}

/// Kind, text and mark of every value and every key, in file order.
void dump(const Value& v, std::string& out) {
  out += mark_text(v.mark());
  switch (v.kind()) {
    case Value::Kind::null:
      out += " ~\n";
      return;
    case Value::Kind::scalar:
      out += " '" + v.text() + "'\n";
      return;
    case Value::Kind::sequence:
      out += " [\n";
      for (const Value& item : v.items()) dump(item, out);
      out += "]\n";
      return;
    case Value::Kind::map:
      out += " {\n";
      for (const auto& [key, value] : v.entries()) {
        out += key + " at " + mark_text(v.key_mark(key)) + ": ";
        dump(value, out);
      }
      out += "}\n";
      return;
  }
}

std::string tree_or_error(const std::string& text, bool full_parser) {
  try {
    const Value v = full_parser ? chord::read_yaml_text_full_parser(text, "t.yaml")
                                : chord::read_yaml_text(text, "t.yaml");
    std::string out;
    dump(v, out);
    return out;
  } catch (const chord::InputError& e) {
    return std::string("error: ") + e.what();
  }
}

/// Counts events; true when the scanner read the whole text.
struct Counter : YAML::EventHandler {
  long events = 0;
  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override { ++events; }
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override { ++events; }
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {
    ++events;
  }
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    ++events;
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    ++events;
  }
  void OnMapEnd() override {}
};

bool scanned(const std::string& text) {
  Counter c;
  return chord::scan_plain_yaml(text, c);
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST(PlainYaml, EveryCatalogueRunFileGivesYamlCppsTree) {
  int files = 0, fast = 0;
  for (const auto& entry : fs::recursive_directory_iterator(CHORD_SOURCE_DIR "/configs")) {
    if (entry.path().extension() != ".yaml") continue;
    const std::string text = read_text(entry.path());
    EXPECT_EQ(tree_or_error(text, false), tree_or_error(text, true)) << entry.path();
    ++files;
    fast += scanned(text) ? 1 : 0;
  }
  EXPECT_GT(files, 50);
  EXPECT_GT(fast, 0);  // the fast scanner reads some of them itself
}

TEST(PlainYaml, GeneratedFramesAreReadByTheFastScanner) {
  const std::string text =
      "title: Generated 2D steel moment frame, 1 storeys x 1 bays\n"
      "# a comment\n"
      "dimension: 2\n"
      "materials:\n  steel: {type: elastic, E: 2.1e+11, nu: 0.3}\n"
      "nodes:\n  1: [0, 0]\n  2: [6, -0.5]   # trailing\n\n  3: [.5, 3]\n"
      "elements:\n  - {type: quartic, section: beam, connect: [[1, 2], [2, 3]]}\n"
      "  - id: 7\n    type: cubic\n    nodes: [1, 3]\n"
      "restraints:\n  - {nodes: [1, 2], dofs: all}\n"
      "loads:\n    - {node: 3, dof: ux, force: 8200}\n"
      "empty:\nnothing: ~\nlist: []\nmap: {}\n"
      "output:\n  track:\n    - {node: 3, dof: ux}\n";
  EXPECT_TRUE(scanned(text));
  EXPECT_EQ(tree_or_error(text, false), tree_or_error(text, true));
}

TEST(PlainYaml, IndicatorsInsideBlockScalarsAndFlowOverLinesAreReadByTheFastScanner) {
  const std::vector<std::string> texts = {
      "title: Lee's frame, 5 quartic elements\n",
      "title: a \"quoted\" word, 5 % damping & more! a|b >c `d` @e\n",
      "glob: ../ground-motions/ida-suite/*.AT2\n",
      "a: 30   # a comment after a block scalar\nb: x # c\n",
      "a:\n  - {control: automatic, kind: translation, sign: load,\n"
      "     stop: [{load_factor: {between: [-2.0, 2.0]}},\n"
      "            {node: 3, dof: uy}]}\n  - 2\n",
      "a: [1,\n  2]\nb: {c: 1,\n d: [3, 4\n  ]}\n",
      "a: [\n  1, 2\n  ]\n",
  };
  for (const std::string& text : texts) {
    EXPECT_TRUE(scanned(text)) << "text: " << text;
    EXPECT_EQ(tree_or_error(text, false), tree_or_error(text, true)) << "text: " << text;
  }
}

TEST(PlainYaml, AnythingElseIsLeftToYamlCppWithItsMessages) {
  const std::vector<std::string> texts = {
      "",
      "# only a comment\n",
      "a: 1\na: 2\n",                             // a duplicate key
      "a: {b: 1, b: 2}\n",                        // a duplicate key in a flow map
      "a: [1, 2\n",                               // an unclosed flow sequence
      "a: [1, 2,]\n",                             // a trailing comma
      "a: 'quoted'\nb: \"double\"\n",             // quotes
      "a: &x [1, 2]\nb: *x\n",                    // anchors and aliases
      "a: !!str 1\n",                             // a tag
      "a: |\n  text\n",                           // a literal block
      "a: one\n  two\n",                          // a multi-line scalar
      "a:\n- 1\n- 2\n",                           // a sequence at its key's column
      "a:\tb\n",                                  // a tab
      "a: 1\r\nb: 2\r\n",                         // CR LF
      "a: 1\n---\nb: 2\n",                        // a second document
      "- 1\n- 2\n",                               // not a map
      "a: b: c\n",                                // a map in a scalar
      "a: [b: 1]\n",                              // a compact map in a flow sequence
      "a:\n  b: 1\n   c: 2\n",                    // inconsistent indentation
      "a:\n    b: 1\n  c: 2\n",                   // a dedent to no level
      "a: {b}\n",                                 // a flow map key without a value
      "a: {b: }\n",                               // an empty flow value
      "a: [1,\n  2]\n",                           // a flow sequence over two lines
      "a: x#y\nb: [1]# c\n",                      // '#' that is not a comment
      "a: -\nb: - 1\n",                           // a lone dash
      "<<: {a: 1}\n",                             // a merge key
      "null: 1\n",                                // a null key
      "a:\n  - b: 1\n    c: [2, 3]\n  - d: 4\n",  // compact maps in a sequence
      "a:\n  -   b: 1\n      c: 2\n",             // a compact map further right
      "a:\n  - b: 1\n   c: 2\n",                  // a compact map misaligned
      "a: 1 # c\n  # indented comment\nb: 2\n",   // a comment indented more
      "a: {b: [1, {c: -2.5e-3}], d: x y }\n",     // nesting, inner blanks
      "a: [~, null, Null, NULL, -, 1]\n",         // null scalars and a lone dash
      "a: ...\n...\n",                            // a document end
      "a: 1\n  \nb: 2\n",                         // a blank line of spaces
      "k.e-y+: v\n_x: (1/2)\n",                   // key and scalar characters
      "a: \xc3\xa9t\xc3\xa9\n",                   // UTF-8
      "a: [[[[[[[[[[1]]]]]]]]]]\n",               // deep nesting
      "a: [1,\n2]\n",                             // a flow line not indented
      "a:\n  b: [1,\n  2]\n",                     // a flow line at its block's column
      "a: [1,\n\n  2]\n",                         // a blank line inside a flow collection
      "a: [1, # c\n  2]\n",                       // a comment inside a flow collection
      "a: {b:\n  1}\n",                           // a flow value on the next line
      "a: [1\n  , 2]\n",                          // a comma on the next line
      "a: [x y\n  z]\n",                          // a multi-line flow scalar
      "a: [it's]\nb: {c: 5 %}\n",                 // indicators in flow scalars
      "a: x[1]\nb: y{2}\nc: d\\e\n",              // brackets, backslash in block scalars
      "a: 'b' c\n",                               // a quoted scalar followed by text
      "a: b 'c\n  d'\n",                          // a quote and a continuation line
      "a: [1,\n  2]x\n",                          // text after a multi-line flow
      "a: [1,\n  2]# c\n",                        // '#' right after a flow collection
  };
  for (const std::string& text : texts)
    EXPECT_EQ(tree_or_error(text, false), tree_or_error(text, true)) << "text: " << text;
}
