// Study files (io/study_file.hpp): every scenario under every variant, labelled and with the
// overrides in order, and each mistake reported at its line.

#include "sepdyn/io/study_file.hpp"

#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "sepdyn/common/error.hpp"
#include "sepdyn/io/scenario_file.hpp"

namespace sepdyn {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

const std::string kFolder = std::string(SEPDYN_SOURCE_DIR) + "/examples/standing";
const std::string kPath = kFolder + "/a-study.yaml";  // never written: scenarios resolve beside it

TEST(StudyFile, EveryScenarioUnderEveryVariantInOrder) {
  const StudyFile s = parse_study(R"(study: s
scenarios:
  - {label: ankle, file: strategy-ankle.yaml, set: [simulation.end_time=2]}
  - {label: hip, file: strategy-hip.yaml}
variants:
  - {label: translation}
  - {label: rotation, set: [base.x.profile.to=0, base.tilt.mode=prescribed]}
)",
                                  kPath);
  ASSERT_EQ(s.runs.size(), 4u);
  EXPECT_EQ(s.runs[0].label, "ankle-translation");
  EXPECT_EQ(s.runs[1].label, "ankle-rotation");
  EXPECT_EQ(s.runs[3].label, "hip-rotation");
  EXPECT_EQ(s.runs[0].scenario, kFolder + "/strategy-ankle.yaml");
  EXPECT_EQ(s.runs[1].overrides,
            (std::vector<std::string>{"simulation.end_time=2", "base.x.profile.to=0",
                                      "base.tilt.mode=prescribed"}));
  EXPECT_TRUE(s.runs[2].overrides.empty());
  EXPECT_TRUE(is_study_text("study: s\n"));
  EXPECT_FALSE(is_study_text("name: s\n"));
  EXPECT_FALSE(is_study_text("[unclosed"));
}

TEST(StudyFile, OneScenarioIsLabelledByItsVariantsAndNoVariantsByTheScenario) {
  const StudyFile one = parse_study(
      "study: s\nscenarios: [{label: p, file: deficits.yaml}]\nvariants: [{label: healthy}, "
      "{label: eyes-closed, set: [controller.deficit=eyes-closed]}]\n",
      kPath);
  ASSERT_EQ(one.runs.size(), 2u);
  EXPECT_EQ(one.runs[1].label, "eyes-closed");
  const StudyFile plain = parse_study(
      "study: s\nscenarios: [{label: a, file: deficits.yaml}, {label: b, file: "
      "senses.yaml}]\n",
      kPath);
  ASSERT_EQ(plain.runs.size(), 2u);
  EXPECT_EQ(plain.runs[1].label, "b");
}

TEST(StudyFile, MistakesAreNamedAtTheirLine) {
  const auto parse = [](const std::string& text) { return parse_study(text, kPath); };
  EXPECT_THAT([&] { parse("study: s\nscenarios: [{label: a, file: nowhere.yaml}]\n"); },
              ThrowsMessage<InputError>(HasSubstr("no such scenario file")));
  EXPECT_THAT(
      [&] {
        parse(
            "study: s\nscenarios:\n  - {label: a, file: deficits.yaml}\n  - {label: a, file: "
            "senses.yaml}\n");
      },
      ThrowsMessage<InputError>(AllOf(HasSubstr(":4"), HasSubstr("given twice"))));
  EXPECT_THAT([&] { parse("study: s\nscenarios: [{label: a/b, file: deficits.yaml}]\n"); },
              ThrowsMessage<InputError>(HasSubstr("plain name")));
  EXPECT_THAT([&] { parse("study: s\n"); }, ThrowsMessage<InputError>(HasSubstr("scenarios")));
  EXPECT_THAT(
      [&] { parse("study: s\nscenarios: [{label: a, file: deficits.yaml, sets: [x=1]}]\n"); },
      ThrowsMessage<InputError>(HasSubstr("sets")));
  EXPECT_THAT([&] { parse("study: ../up\nscenarios: [{label: a, file: deficits.yaml}]\n"); },
              ThrowsMessage<InputError>(HasSubstr("plain name")));
}

// analyze, sweep, compare and Python read one scenario: a study file given to them is named as
// one, not reported as a scenario with an unknown key `study`
TEST(StudyFile, GivenWhereOneScenarioIsExpectedItIsNamedAsAStudy) {
  EXPECT_THAT([] { (void)load_scenario(kFolder + "/strategies.yaml"); },
              ThrowsMessage<InputError>(AllOf(HasSubstr("strategies.yaml:7: study = strategies"),
                                              HasSubstr("a study file"),
                                              HasSubstr("give one of the files its `scenarios`"))));
}

}  // namespace
}  // namespace sepdyn
