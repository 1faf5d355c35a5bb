// Reading a motion profile from its YAML map: every profile type of docs/scenarios.md.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>

#include "scenario_reading.hpp"

#include "sepdyn/common/error.hpp"
#include "sepdyn/model/band_noise.hpp"
#include "sepdyn/model/sea_spectrum.hpp"

namespace sepdyn::io {
namespace {

// a random profile's seed: the same seed, the same signal
std::uint64_t parse_seed(const Reader& r) {
  return static_cast<std::uint64_t>(r.number(
      "seed", 1.0, [](double v) { return v >= 0.0 && v == std::floor(v) && v < 9.0e15; },
      "must be a whole number >= 0"));
}

int parse_components(const Reader& r, int fallback) {
  return static_cast<int>(r.number(
      "components", fallback, [](double v) { return v == std::floor(v); },
      "must be a whole number"));
}

void parse_band(const Reader& r, double& low, double& high) {
  if (!r.has("band")) return;
  const std::vector<double> ends = r.numbers("band");
  if (ends.size() != 2)
    r.fail("band", std::to_string(ends.size()) + " numbers", "give [low, high]");
  low = ends[0];
  high = ends[1];
}

}  // namespace

// an irregular sea (docs/deck.md): JONSWAP, gamma 1 for Pierson-Moskowitz
SeaState read_sea(const Reader& r, ReadContext& ctx) {
  SeaState sea;
  sea.significant_height = r.number("hs");
  sea.peak_period = r.number("tp");
  sea.gamma = r.number("gamma", sea.gamma);
  sea.components = parse_components(r, sea.components);
  sea.seed = parse_seed(r);
  parse_band(r, sea.low, sea.high);
  located(r, "hs", [&] { check_sea_state(sea, r.path()); });
  if (!jonswap_valid(sea)) {
    ctx.warnings.push_back(r.where("tp") + ": " + r.path() +
                           ".tp = " + std::to_string(sea.peak_period) +
                           " s: outside JONSWAP's usual range for this hs, 3.6 sqrt(hs) < tp < "
                           "5 sqrt(hs); DNV-RP-C205 gives gamma = " +
                           std::to_string(suggested_gamma(sea)) + " for this sea");
  }
  return sea;
}

MotionProfile read_profile(const Reader& r, ReadContext& ctx) {
  r.expect_keys({"type",
                 "of",
                 "initial",
                 "value",
                 "rate",
                 "amplitude",
                 "angular_frequency",
                 "frequency",
                 "phase",
                 "offset",
                 "from",
                 "to",
                 "start",
                 "duration",
                 "file",
                 "time",
                 "values",
                 "terms",
                 "coefficients",
                 "max_file_mb",
                 "hs",
                 "tp",
                 "gamma",
                 "components",
                 "seed",
                 "band",
                 "rms",
                 "psd",
                 "quantity",
                 "sea",
                 "wave",
                 "rao",
                 "column"});
  const std::string type =
      r.choice("type", {"constant", "constant_rate", "polynomial", "sine", "smooth_ramp", "table",
                        "sum", "sea", "random", "rao"});
  const std::string of = r.choice("of", {"value", "rate"}, "value");
  MotionProfile p;
  if (type == "constant") {
    p = MotionProfile::constant(r.number("value", 0.0));
  } else if (type == "constant_rate") {
    p = MotionProfile::constant_rate(r.number("value", 0.0), r.number("rate"));
  } else if (type == "polynomial") {
    p = MotionProfile::polynomial(r.numbers("coefficients"));
  } else if (type == "sine") {
    double w = 0.0;
    if (r.has("frequency")) {
      w = 2.0 * std::numbers::pi *
          r.number("frequency", std::nullopt, non_negative, "must be >= 0 (Hz)");
    } else {
      w = r.number("angular_frequency", std::nullopt, non_negative, "must be >= 0 (rad/s)");
    }
    p = MotionProfile::sine(r.number("amplitude"), w, r.number("phase", 0.0),
                            r.number("offset", 0.0));
    if (w > 0.0)
      ctx.disturbance_period = std::max(ctx.disturbance_period, 2.0 * std::numbers::pi / w);
  } else if (type == "smooth_ramp") {
    p = MotionProfile::smooth_ramp(r.number("from"), r.number("to"),
                                   r.number("start", 0.0, non_negative, "must be >= 0 (s)"),
                                   r.number("duration", std::nullopt, positive, "must be > 0 (s)"));
  } else if (type == "table") {
    try {
      if (r.has("file")) {
        std::filesystem::path file = r.text("file");
        if (file.is_relative()) file = std::filesystem::path(ctx.directory) / file;
        // the size limit guards against a wrong path (a device, a huge log); a real table may
        // lift it
        const double mb = r.number(
            "max_file_mb", static_cast<double>(MotionProfile::kMaxTableBytes) / 1e6,
            [](double v) { return v > 0.0 && v <= 1e6; }, "must be in (0, 1e6] (MB)");
        p = MotionProfile::table_from_csv(file.string(), static_cast<std::uintmax_t>(mb * 1e6),
                                          r.text("column", ""));
      } else {
        p = MotionProfile::table(r.numbers("time"), r.numbers("values"), r.path());
      }
    } catch (const InputError& e) {
      throw InputError(r.where() + ": " + r.path() + ": " + e.what());
    }
  } else if (type == "sea") {
    p = sea_elevation(read_sea(r, ctx));
  } else if (type == "rao") {
    // a deck point's response to the sea or to one wave through its RAO (docs/deck.md)
    const Reader table = r.child("rao");
    table.expect_keys({"frequency", "gain", "phase"});
    ResponseTable rao{table.numbers("frequency"), table.numbers("gain"), table.numbers("phase")};
    located(r, "rao", [&] { rao.check(table.path()); });
    if (r.has("sea") == r.has("wave"))
      r.fail(r.has("sea") ? "wave" : "rao", r.has("sea") ? "given with sea" : "given",
             "give the sea (sea: {hs, tp, ...}) or one regular wave (wave: {amplitude, "
             "frequency, phase}), one of them");
    if (r.has("sea")) {
      const Reader sea = r.child("sea");
      sea.expect_keys({"hs", "tp", "gamma", "components", "seed", "band"});
      p = sea_response(read_sea(sea, ctx), rao);
    } else {
      const Reader wave = r.child("wave");
      wave.expect_keys({"amplitude", "frequency", "phase"});
      const double w = wave.number("frequency", std::nullopt, positive, "must be > 0 (rad/s)");
      p = wave_response(wave.number("amplitude"), w, wave.number("phase", 0.0), rao);
      ctx.disturbance_period = std::max(ctx.disturbance_period, 2.0 * std::numbers::pi / w);
    }
  } else if (type == "random") {
    // band-limited random forcing (model/band_noise.hpp): a flat density over the band (Hz),
    // given as its rms or as the density itself, of the coordinate, its rate or acceleration
    BandNoise noise;
    parse_band(r, noise.low, noise.high);
    const std::string quantity = r.choice("quantity", {"value", "rate", "acceleration"}, "value");
    noise.quantity = quantity == "rate"           ? BandNoise::Quantity::Rate
                     : quantity == "acceleration" ? BandNoise::Quantity::Acceleration
                                                  : BandNoise::Quantity::Value;
    if (r.has("rms") == r.has("psd"))
      r.fail(r.has("rms") ? "psd" : "type", r.has("rms") ? "given with rms" : "random",
             "give the band's rms or its one-sided density psd (units^2 / Hz), one of them");
    if (r.has("rms")) {
      noise.rms = r.number("rms");
    } else {
      const double psd = r.number("psd", std::nullopt, positive, "must be > 0 (units^2 / Hz)");
      noise.rms = std::sqrt(psd * (noise.high - noise.low));
    }
    noise.components = parse_components(r, noise.components);
    noise.seed = parse_seed(r);
    located(r, "band", [&] { check_band_noise(noise, r.path()); });
    p = band_noise(noise);
  } else {  // sum
    const auto terms = r.list("terms", true);
    if (terms.empty()) r.fail("terms", "[]", "a sum needs at least one term");
    p = read_profile(terms[0], ctx);
    for (std::size_t i = 1; i < terms.size(); ++i) {
      MotionProfile t = read_profile(terms[i], ctx);
      if (t.is_rate() != p.is_rate()) {
        terms[i].fail("of", t.is_rate() ? "'rate'" : "'value'",
                      "every term of a sum must be given on the same level");
      }
      p.add(t);
    }
  }
  if (of == "rate") p = p.of_rate(r.number("initial", 0.0));
  return p;
}

}  // namespace sepdyn::io
