#include "sepdyn/io/report.hpp"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <future>
#include <limits>
#include <sstream>
#include <string_view>
#include <vector>

#include "page_template.hpp"
#include "report_assets.hpp"

#include "sepdyn/common/error.hpp"
#include "sepdyn/contact/contact.hpp"
#include "sepdyn/io/ergonomics.hpp"
#include "sepdyn/io/report_animation.hpp"

namespace sepdyn {
namespace {

std::string format(double v) {
  if (!std::isfinite(v)) return "-";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", v);
  return buffer;
}

// every k-th row and the last, at most kMaxPlottedRows
std::vector<std::size_t> plotted_rows(std::size_t rows) {
  const std::size_t stride =
      std::max<std::size_t>(1, (rows + kMaxPlottedRows - 1) / kMaxPlottedRows);
  std::vector<std::size_t> out;
  for (std::size_t r = 0; r < rows; r += stride) out.push_back(r);
  if (rows > 0 && out.back() != rows - 1) out.push_back(rows - 1);
  return out;
}

}  // namespace

namespace {

// RFC 4648 base64 of bytes, appended to out (sized once: a character at a time would check the
// capacity of out four times for every three bytes)
void append_base64(const std::vector<unsigned char>& bytes, std::string& out) {
  static constexpr char kDigits[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::size_t at = out.size();
  out.resize(at + (bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 3 <= bytes.size(); i += 3) {
    const std::uint32_t v = (bytes[i] << 16) | (bytes[i + 1] << 8) | bytes[i + 2];
    for (const int shift : {18, 12, 6, 0}) out[at++] = kDigits[(v >> shift) & 63];
  }
  if (const std::size_t rest = bytes.size() - i; rest > 0) {
    const std::uint32_t v = (bytes[i] << 16) | (rest > 1 ? bytes[i + 1] << 8 : 0);
    out[at++] = kDigits[(v >> 18) & 63];
    out[at++] = kDigits[(v >> 12) & 63];
    out[at++] = rest > 1 ? kDigits[(v >> 6) & 63] : '=';
    out[at++] = '=';
  }
}

constexpr std::uint16_t kLevels = 65534, kNotFinite = 65535;

// a value as the page draws it: float, non-finite as NaN, beyond float's range its largest
float plotted(double v) {
  if (!std::isfinite(v)) return std::numeric_limits<float>::quiet_NaN();
  return std::abs(v) < 3.4e38 ? static_cast<float>(v) : (v > 0 ? 3.4e38f : -3.4e38f);
}

}  // namespace

std::string columns_text(const Trajectory& trajectory) {
  const std::vector<std::size_t> rows = plotted_rows(trajectory.num_rows());
  std::string out = "{";
  out.reserve(trajectory.num_columns() * (rows.size() * 8 / 3 + 80));
  std::vector<unsigned char> bytes;
  std::vector<float> column(rows.size());
  char number[32];
  for (std::size_t c = 0; c < trajectory.num_columns(); ++c) {
    if (c) out += ',';
    out += nlohmann::json(trajectory.names()[c]).dump() + ":";
    for (std::size_t i = 0; i < rows.size(); ++i) column[i] = plotted(trajectory.at(rows[i], c));
    const bool constant =
        !column.empty() && std::all_of(column.begin(), column.end(), [&](float v) {
          return std::bit_cast<std::uint32_t>(v) == std::bit_cast<std::uint32_t>(column[0]);
        });
    if (constant) {
      out += "{\"constant\":";
      if (std::isnan(column[0])) {
        out += "null";
      } else {
        const auto r = std::to_chars(number, number + sizeof number, column[0]);
        out.append(number, r.ptr);
      }
      out += ",\"rows\":" + std::to_string(rows.size()) + "}";
      continue;
    }
    // quantised to 16 bits over the column's span (1.5e-5 of it, far below a pixel), little-
    // endian, in base64: 2.7 characters a value; 65535 is a non-finite value
    float lo = INFINITY, hi = -INFINITY;
    for (const float v : column) {
      if (std::isnan(v)) continue;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    bytes.resize(2 * column.size());
    const double scale = hi > lo ? kLevels / (static_cast<double>(hi) - lo) : 0.0;
    for (std::size_t i = 0; i < column.size(); ++i) {
      const float v = column[i];
      // the level rounded half up (v - lo >= 0)
      const std::uint16_t k =
          std::isnan(v) ? kNotFinite
                        : static_cast<std::uint16_t>((static_cast<double>(v) - lo) * scale + 0.5);
      bytes[2 * i] = static_cast<unsigned char>(k & 0xff);
      bytes[2 * i + 1] = static_cast<unsigned char>(k >> 8);
    }
    out += "{\"min\":";
    out.append(number,
               std::to_chars(number, number + sizeof number, std::isfinite(lo) ? lo : 0.0f).ptr);
    out += ",\"max\":";
    out.append(number,
               std::to_chars(number, number + sizeof number, std::isfinite(hi) ? hi : 0.0f).ptr);
    out += ",\"q\":\"";
    append_base64(bytes, out);
    out += "\"}";
  }
  return out + "}";
}

nlohmann::json plot_groups(const System& system) {
  const Model& model = system.model();
  nlohmann::json angles = nlohmann::json::array(), forces = nlohmann::json::array(),
                 torques = nlohmann::json::array();
  for (int k = 0; k < model.num_body_coordinates(); ++k) {
    if (model.coordinates()[k].is_angle) angles.push_back(model.coordinates()[k].name);
  }
  for (const Contact& c : system.contacts()) {
    forces.push_back(c.spec.name + ".shear");
    forces.push_back(c.spec.name + ".normal");
  }
  for (const auto& a : model.actuators()) torques.push_back(a.name);
  return {{"angles", angles}, {"forces", forces}, {"torques", torques}};
}

nlohmann::json make_report_data(const ScenarioFile& file,
                                const SimulationResult& result,
                                const nlohmann::json& summary) {
  const Trajectory& tr = result.trajectory;
  const System& system = *file.scenario.system;
  nlohmann::json d;
  d["name"] = file.scenario.name;
  d["description"] = file.scenario.description;
  d["samples"] = tr.num_rows();
  d["completed"] = result.completed;
  d["error"] = result.error;
  nlohmann::json events = nlohmann::json::array();
  for (const ContactEvent& e : result.events) {
    events.push_back({{"time", e.time}, {"label", e.contact + " " + to_string(e.kind)}});
  }
  d["events"] = events;
  d["plotted_samples"] = plotted_rows(tr.num_rows()).size();
  d["units"] = nlohmann::json::object();
  for (std::size_t c = 0; c < tr.num_columns(); ++c) d["units"][tr.names()[c]] = tr.units()[c];
  d.update(plot_groups(system));
  const nlohmann::json& angles = d["angles"];

  // summary table
  nlohmann::json table;
  if (summary.contains("final")) {
    for (const auto& name : angles)
      table["final " + name.get<std::string>() + " [rad]"] =
          format(summary["final"][name.get<std::string>()].is_number()
                     ? summary["final"][name.get<std::string>()].get<double>()
                     : NAN);
    for (const auto& [name, v] : summary["settle_time_s"].items()) {
      if (name != "definition")
        table["settle time " + name + " [s]"] =
            v.is_number() ? format(v.get<double>()) : "not settled (or never moved)";
    }
    for (const auto& [name, v] : summary["contacts"].items()) {
      table[name + " least normal force [N]"] =
          v["min_normal_N"].is_number() ? format(v["min_normal_N"].get<double>()) : "-";
      table[name + " friction needed (stuck) / available"] =
          (v["friction_needed"].is_number() ? format(v["friction_needed"].get<double>())
                                            : std::string("never stuck")) +
          " / " + format(v.value("friction_available", NAN));
    }
  }
  table["wall time [s]"] = format(result.wall_time);
  d["table"] = table;
  d["definitions"] = {
      summary.contains("settle_time_s") ? summary["settle_time_s"].value("definition", "") : "",
      summary.value("contacts_definition", "")};
  // the events in full, for the page's table
  nlohmann::json detail = nlohmann::json::array();
  for (const ContactEvent& e : result.events) {
    detail.push_back({{"time", e.time},
                      {"contact", e.contact},
                      {"kind", to_string(e.kind)},
                      {"modes", std::string(to_string(e.from)) + " -> " + to_string(e.to)},
                      {"impulse_Ns", std::hypot(e.impulse[0], e.impulse[1])},
                      {"energy_lost_J", e.energy_lost}});
  }
  d["event_table"] = detail;
  // a deck's motion sickness dose as it builds, and its interruptions (docs/deck.md)
  if (summary.contains("motion_sickness"))
    d["motion_sickness_dose"] = motion_sickness_dose_json(*file.scenario.system, result.trajectory);
  if (summary.contains("motion_induced_interruptions"))
    d["interruption_times"] = summary["motion_induced_interruptions"]["times_s"];

  return d;
}

namespace {

// Text as HTML character data: the five characters that could open or close markup, escaped.
std::string escape_html(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace

void write_report_page(std::ostream& out,
                       const nlohmann::json& data,
                       const std::string& title,
                       const std::string& columns,
                       const std::string& animation) {
  const std::string heading = escape_html(title), json = data.dump();
  io::write_page(out, report_assets::kTemplate,
                 {{"@TITLE@", heading, false},
                  {"/*UPLOT_CSS*/", report_assets::kUplotCss, false},
                  {"/*UPLOT_JS*/", report_assets::kUplotJs, false},
                  {"/*SEPDYN_DATA*/", json, true},
                  {"/*SEPDYN_COLUMNS*/", columns, true},
                  {"/*SEPDYN_ANIMATION*/", animation, true}});
}

std::string render_report(const nlohmann::json& data,
                          const std::string& title,
                          const std::string& columns,
                          const std::string& animation) {
  std::ostringstream page;
  write_report_page(page, data, title, columns, animation);
  return page.str();
}

void write_report(const ScenarioFile& file,
                  const SimulationResult& result,
                  const nlohmann::json& summary,
                  const std::string& path,
                  const nlohmann::json& extra) {
  std::ofstream out(path);
  if (!out) throw InputError("output file '" + path + "': cannot be opened for writing");
  // the columns (the page's largest part) on a thread of their own, beside the rest
  std::future<std::string> columns =
      std::async(std::launch::async, [&] { return columns_text(result.trajectory); });
  nlohmann::json data = make_report_data(file, result, summary);
  data.update(extra);
  const std::string animation = animation_text(*file.scenario.system, result.trajectory);
  write_report_page(out, data, file.scenario.name, columns.get(), animation);
  if (!out.flush()) throw InputError("output file '" + path + "': write failed");
}

}  // namespace sepdyn
