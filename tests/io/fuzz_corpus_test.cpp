// The fuzz corpus (fuzz/corpus: reproducers of past findings) and every example scenario through
// the fuzzer's own entry point: bad input is an InputError naming its field, never exit 4.

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "scenario_input.hpp"
#include "support/example_files.hpp"
#include <gtest/gtest.h>

namespace {

namespace fs = std::filesystem;
using sepdyn::fuzz::Outcome;

std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

Outcome check(const std::string& text, std::string* message) {
  return sepdyn::fuzz::check_scenario_text(reinterpret_cast<const std::uint8_t*>(text.data()),
                                           text.size(), message);
}

// each reproducer and a fragment its message must contain: the field or the rule it broke
const std::map<std::string, std::string> kRejected = {
    {"non-scalar-key.yaml", "key"},
    {"invalid-utf8-name.yaml", "UTF-8"},
    {"nan-initial.yaml", "th1"},
    {"zero-over-zero-initial.yaml", "th1"},
    {"sine-frequency-1e308.yaml", "not finite"},
    {"massless-body.yaml", "mass"},
    {"contact-far-off-project.yaml", "initial.project"},
    {"output-interval-1e-18.yaml", "output_interval"},
    {"start-time-minus-1e308.yaml", "too many samples"},
    {"start-time-1e15.yaml", "start_time"},
    {"max-steps-1e19.yaml", "max_steps"},
    {"rk4-step-1e-300.yaml", "step"},
    {"duplicate-key.yaml", "given twice"},
    {"second-document.yaml", "document"},
    {"table-dev-zero.yaml", "regular file"},
    {"table-etc-shadow.yaml", "file"},
    {"coordinate-named-time.yaml", "time"},
    {"yaml-cpp-leading-comma-loop.yaml", "YAML map"},
};

TEST(FuzzCorpus, EveryReproducerIsAnInputErrorNamingItsField) {
  const fs::path corpus = fs::path(SEPDYN_SOURCE_DIR) / "fuzz" / "corpus";
  int files = 0;
  for (const auto& entry : fs::directory_iterator(corpus)) {
    const std::string name = entry.path().filename().string();
    std::string message;
    const Outcome outcome = check(read(entry.path()), &message);
    ++files;
    EXPECT_NE(outcome, Outcome::kInternal) << name << ": " << message;
    const auto expected = kRejected.find(name);
    if (expected == kRejected.end()) continue;
    EXPECT_EQ(outcome, Outcome::kRejected) << name;
    EXPECT_NE(message.find(expected->second), std::string::npos) << name << ": " << message;
    EXPECT_LE(message.size(), 400u) << name << ": the value is cut, not echoed whole";
  }
  EXPECT_GE(files, static_cast<int>(kRejected.size()));
}

TEST(FuzzCorpus, TheSecretFileIsNotEchoed) {
  std::string message;
  const fs::path file = fs::path(SEPDYN_SOURCE_DIR) / "fuzz/corpus/table-etc-shadow.yaml";
  ASSERT_EQ(check(read(file), &message), Outcome::kRejected);
  EXPECT_EQ(message.find("root:"), std::string::npos) << message;
}

TEST(FuzzCorpus, EveryExampleWithoutTablesIsValid) {
  // the seed corpus of the fuzzer: each example parses, validates and evaluates at its start
  int examples = 0;
  for (const auto& entry :
       fs::recursive_directory_iterator(fs::path(SEPDYN_SOURCE_DIR) / "examples")) {
    if (entry.path().extension() != ".yaml") continue;
    const std::string text = read(entry.path());
    if (sepdyn::is_study_text(text)) continue;  // a list of scenario runs, not a scenario
    // a table file is read beside its scenario file, which the fuzzer's bare text has not
    if (text.find(" file:") != std::string::npos) continue;
    std::string message;
    EXPECT_EQ(check(text, &message), Outcome::kValid) << entry.path() << ": " << message;
    ++examples;
  }
  EXPECT_GE(examples, 10);
}

}  // namespace
