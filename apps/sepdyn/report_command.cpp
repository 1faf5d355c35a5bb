#include <cstdio>
#include <filesystem>
#include <iostream>

#include "command_support.hpp"
#include "commands.hpp"

#include "sepdyn/common/error.hpp"
#include "sepdyn/io/overlay_report.hpp"

namespace cli {
namespace {

std::string cell(const nlohmann::json& v) {
  if (v.is_null()) return "-";
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number_float()) {
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", v.get<double>());
    return text;
  }
  return v.dump();
}

}  // namespace

int report(const std::vector<std::string>& folders,
           const std::string& output,
           bool force,
           bool quiet) {
  namespace fs = std::filesystem;
  if (folders.empty())
    throw sepdyn::InputError("report: no run folders given (expected one or more)");
  std::vector<sepdyn::RunFolder> runs;
  for (const std::string& folder : folders) runs.push_back(sepdyn::read_run_folder(folder));
  // default: beside the runs, in the first one's parent folder
  fs::path first = fs::path(folders.front()).lexically_normal();
  if (first.filename().empty()) first = first.parent_path();  // "out/run/": the folder "out/run"
  const std::string path =
      !output.empty() ? output : (first.parent_path() / "overlay.html").string();
  if (fs::exists(path) && !force) {
    throw sepdyn::InputError("-o = '" + path +
                             "': the file exists (pass --force to replace it, or another -o)");
  }
  if (fs::is_directory(path))
    throw sepdyn::InputError("-o = '" + path + "': a folder, expected a file name");
  if (const fs::path parent = fs::path(path).parent_path(); !parent.empty())
    fs::create_directories(parent);
  sepdyn::write_overlay_report(runs, path);
  // the comparison, one labelled line per run
  const nlohmann::json table = sepdyn::overlay_table(runs);
  for (const auto& row : table["rows"]) {
    std::string line;
    for (std::size_t c = 0; c < row.size(); ++c) {
      line += (c ? "  " : "") + table["columns"][c].get<std::string>() + " = " + cell(row[c]);
    }
    std::printf("%s\n", line.c_str());
  }
  if (!quiet) std::cerr << "sepdyn: wrote " << path << "\n";
  return kOk;
}

}  // namespace cli
