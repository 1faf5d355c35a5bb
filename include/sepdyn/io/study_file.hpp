#pragma once
/// \file
/// A study file: several runs of one or more scenarios, compared on one page. Each scenario is
/// run under each variant (a list of `--set` overrides), into `<folder>/<scenario>-<variant>/`,
/// and `sepdyn run` then overlays them all in `<folder>/overlay.html` (overlay_report.hpp):
///
///     study: strategies
///     description: "..."
///     scenarios:
///       - {label: ankle, file: strategy-ankle.yaml}
///       - {label: hip, file: strategy-hip.yaml, set: [...]}
///     variants:                       # optional: one variant without overrides
///       - {label: translation}
///       - {label: rotation, set: [base.x.profile.to=0, ...]}
///
/// Scenario files are found relative to the study file's folder. With one scenario, a run is
/// labelled by its variant alone.

#include <string>
#include <vector>

namespace sepdyn {

struct StudyRun {
  std::string label;     ///< "<scenario>-<variant>" (the variant's alone with one scenario)
  std::string scenario;  ///< the scenario file's path
  std::vector<std::string> overrides;  ///< the scenario's `set`, then the variant's
};

struct StudyFile {
  std::string name, description, source;
  std::vector<StudyRun> runs;  ///< scenarios slowest, variants fastest
};

/// Whether a scenario text is a study (its top-level map has `study`). False for text that is
/// not YAML, which the scenario parser then reports.
bool is_study_text(const std::string& text);

/// Parses a study. Throws InputError "file:line: field = value: rule" for a missing or unknown
/// field, a label that is empty, repeated or not a plain name (letters, digits, '.', '_', '-'),
/// or a scenario file that does not exist.
StudyFile parse_study(const std::string& text, const std::string& path);

}  // namespace sepdyn
