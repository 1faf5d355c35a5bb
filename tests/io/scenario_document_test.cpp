// The scenario document (src/io/yaml_reader.hpp): a --set copies only the nodes on its path, so
// that every run of a sweep reads one shared, unchanged document, from several threads at once.

#include <fstream>
#include <iterator>
#include <thread>

#include "yaml_reader.hpp"
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "sepdyn/common/error.hpp"
#include "sepdyn/io/scenario_file.hpp"

namespace sepdyn::io {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

const char* const kText =
    "a:\n"
    "  b: 1\n"
    "  c: [x, y]\n"
    "d: 2\n";

const DocNode& at(const DocPtr& root, const char* key) {
  const DocNode* n = root->find(key);
  EXPECT_NE(n, nullptr) << key;
  return *n;
}

TEST(ScenarioDocument, AnOverrideCopiesOnlyThePathItChanges) {
  const DocPtr doc = load_document(kText, "f.yaml");
  const DocPtr set = with_override(doc, "a.c[1]=z");
  // the document is as read
  EXPECT_EQ(at(doc, "a").find("c")->list[1]->scalar, "y");
  EXPECT_EQ(at(doc, "a").find("c")->list[1]->line, 2);
  // the copy has the new value, marked as the --set's
  const DocNode& element = *at(set, "a").find("c")->list[1];
  EXPECT_EQ(element.scalar, "z");
  ASSERT_TRUE(element.set_by);
  EXPECT_EQ(*element.set_by, "a.c[1]=z");
  // the nodes on the path are copies; the rest, the same nodes
  EXPECT_NE(&at(set, "a"), &at(doc, "a"));
  EXPECT_EQ(&at(set, "d"), &at(doc, "d"));
  EXPECT_EQ(at(set, "a").find("b"), at(doc, "a").find("b"));
  EXPECT_EQ(at(set, "a").find("c")->list[0], at(doc, "a").find("c")->list[0]);
  // a new key, and maps under it, are added after the file's keys
  const DocPtr added = with_override(doc, "a.e.f=3");
  ASSERT_EQ(at(added, "a").map.size(), 3u);
  EXPECT_EQ(at(added, "a").map[2].first, "e");
  EXPECT_EQ(at(added, "a").map[2].second->find("f")->scalar, "3");
  EXPECT_EQ(at(doc, "a").map.size(), 2u);
  // a value that is a map keeps its structure, every node of it the --set's
  const DocPtr mapped = with_override(doc, "d={u: 1, v: [2]}");
  EXPECT_EQ(at(mapped, "d").find("v")->list[0]->scalar, "2");
  EXPECT_TRUE(at(mapped, "d").find("v")->list[0]->set_by);
}

// A plain number is taken without the YAML parser: the same scalar the parser reads. What only
// looks like one ("---" and "..." end a YAML document, "-" starts a list) goes to the parser.
TEST(ScenarioDocument, ANumberOverrideIsTheScalarYamlReads) {
  const DocPtr doc = load_document(kText, "f.yaml");
  for (const char* text : {"300", "-0.3", "+2", ".5", "5.", "1e-05", "4.5E+3", "-1e300", "0"}) {
    EXPECT_TRUE(is_plain_number(text)) << text;
    const std::string set = std::string("d=") + text;
    const DocPtr overridden = with_override(doc, set);
    const DocNode& fast = at(overridden, "d");
    const YAML::Node parsed = YAML::Load(text);
    ASSERT_TRUE(parsed.IsScalar()) << text;
    EXPECT_EQ(fast.kind, DocNode::Kind::Scalar);
    EXPECT_EQ(fast.scalar, parsed.Scalar()) << text;
    ASSERT_TRUE(fast.set_by);
    EXPECT_EQ(*fast.set_by, set);
    EXPECT_EQ(fast.line, -1);
  }
  for (const char* text : {"", "-", "---", "...", "1.2.3", "e5", "--5", "0x10", "1 2", "inf"})
    EXPECT_FALSE(is_plain_number(text)) << text;
  // "---" is YAML's document marker: the parser's null, not a scalar
  const DocPtr marker = with_override(doc, "d=---");
  EXPECT_EQ(at(marker, "d").kind, DocNode::Kind::Null);
}

TEST(ScenarioDocument, AnOverrideItCannotApplyIsRefusedNamingIt) {
  const DocPtr doc = load_document(kText, "f.yaml");
  const auto refused = [&](const char* set, const char* message) {
    EXPECT_THAT([&] { with_override(doc, set); }, ThrowsMessage<InputError>(HasSubstr(message)))
        << set;
  };
  refused("=1", "expected key=value");
  refused(".=1", "expected key=value");
  refused("d.x=1", "x is not inside a map");
  refused("a.c[5]=1", "a.c has no element [5] (it has 2");
  refused("a.b[0]=1", "a.b has no element [0] (it is not a list in the file");
  refused("a.c[-1]=1", "[-1] is not a list index");
  refused("a.b=[1,", "the value '[1,' is not valid YAML");
  refused("a.b={k: 1, k: 2}", "--set 'a.b={k: 1, k: 2}':1: k is given twice");
}

std::string case1() {
  std::ifstream in(std::string(SEPDYN_SOURCE_DIR) + "/examples/paper/case1.yaml");
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(ScenarioDocument, OneParsedScenarioBuildsFromSeveralThreadsAsFromOne) {
  const ParsedScenario parsed(case1(), "case1.yaml");
  const auto gain = [](int i) { return "controller.kp=" + std::to_string(300 + i); };
  constexpr int kBuilds = 40;
  std::vector<nlohmann::json> serial(kBuilds), threaded(kBuilds);
  for (int i = 0; i < kBuilds; ++i) serial[i] = parsed.build({gain(i)}).resolved;
  std::vector<std::thread> workers;
  for (int w = 0; w < 2; ++w) {
    workers.emplace_back([&, w] {
      for (int i = w; i < kBuilds; i += 2) threaded[i] = parsed.build({gain(i)}).resolved;
    });
  }
  for (std::thread& t : workers) t.join();
  for (int i = 0; i < kBuilds; ++i) {
    EXPECT_EQ(threaded[i], serial[i]) << i;
    EXPECT_EQ(serial[i]["controller"]["kp"], 300 + i);
  }
  EXPECT_EQ(parsed.build({}).resolved["controller"]["kp"], 400);
}

}  // namespace
}  // namespace sepdyn::io
