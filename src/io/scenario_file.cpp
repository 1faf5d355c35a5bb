#include "sepdyn/io/scenario_file.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "yaml_reader.hpp"

#include "sepdyn/common/error.hpp"
#include "sepdyn/control/ankle.hpp"
#include "sepdyn/control/sensory.hpp"
#include "sepdyn/dynamics/dynamics.hpp"
#include "sepdyn/model/band_noise.hpp"
#include "sepdyn/model/human.hpp"
#include "sepdyn/model/paper_biped.hpp"
#include "sepdyn/model/sea_spectrum.hpp"
#include "sepdyn/model/skateboard.hpp"
#include "sepdyn/sim/initial_state.hpp"
#include "sepdyn/sim/mode_switching.hpp"
#include "sepdyn/sim/paper_cases.hpp"

namespace sepdyn {
namespace {

using io::Reader;

auto positive = [](double v) { return v > 0.0; };

// wraps a lookup so that its InputError carries the file and line
template <typename F>
auto located(const Reader& r, const std::string& key, F&& f) {
  try {
    return f();
  } catch (const InputError& e) {
    throw InputError(r.where(key) + ": " + e.what());
  }
}
auto non_negative = [](double v) { return v >= 0.0; };

struct Context {
  std::string directory;  // for relative table files
  double disturbance_period = 0.0;
  std::vector<ContactSpec> model_contacts;  // contacts a built-in model supplies
  std::vector<std::string> warnings;        // accepted, but worth saying (ScenarioFile::warnings)
};

// ---- motion profiles -------------------------------------------------------------------------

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

// an irregular sea (docs/deck.md): JONSWAP, gamma 1 for Pierson-Moskowitz
SeaState parse_sea(const Reader& r, Context& ctx) {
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

MotionProfile parse_profile(const Reader& r, Context& ctx) {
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
    p = sea_elevation(parse_sea(r, ctx));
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
      p = sea_response(parse_sea(sea, ctx), rao);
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
    p = parse_profile(terms[0], ctx);
    for (std::size_t i = 1; i < terms.size(); ++i) {
      MotionProfile t = parse_profile(terms[i], ctx);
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

// ---- model and base ----------------------------------------------------------------------------

// A drive's fields after its mode: the profile and, if dynamic, its inertia, damping, stiffness
// and servo (a prescribed one refuses those). A base coordinate's inertia is required (> 0: the
// base frame has no mass of its own); a joint coordinate's adds to its bodies' (>= 0).
BaseCoordinateSpec parse_drive(const Reader& r, Context& ctx, BaseMode mode, bool of_base) {
  BaseCoordinateSpec c;
  c.mode = mode;
  c.profile =
      r.has("profile") ? parse_profile(r.child("profile"), ctx) : MotionProfile::constant(0.0);
  if (c.mode == BaseMode::Dynamic) {
    c.inertia = of_base
                    ? r.number("inertia", std::nullopt, positive,
                               "a dynamic base coordinate needs an inertia > 0")
                    : r.number("inertia", 0.0, non_negative, "must be >= 0 (added to its bodies')");
    c.damping = r.number("damping", 0.0, non_negative, "must be >= 0");
    c.stiffness = r.number("stiffness", 0.0, non_negative, "must be >= 0");
    if (auto s = r.optional_child("servo")) {
      s->expect_keys({"gain", "kp", "ki", "kd"});
      c.servo.gain = s->number("gain", std::nullopt, non_negative, "must be >= 0");
      c.servo.kp = s->number("kp", 1.0, non_negative, "must be >= 0");
      c.servo.ki = s->number("ki", 0.0, non_negative, "must be >= 0");
      c.servo.kd = s->number("kd", 0.0, non_negative, "must be >= 0");
    }
  } else {
    for (const char* key : {"inertia", "damping", "stiffness", "servo"}) {
      if (r.has(key))
        r.fail(key, "given", "only a dynamic coordinate takes this (set mode: dynamic)");
    }
  }
  return c;
}

BaseCoordinateSpec parse_base_coordinate(const Reader& r, BaseAxis axis, Context& ctx) {
  r.expect_keys({"mode", "profile", "inertia", "damping", "stiffness", "servo"});
  const std::string mode = r.choice("mode", {"prescribed", "dynamic"}, "prescribed");
  BaseCoordinateSpec c = parse_drive(
      r, ctx, mode == "dynamic" ? BaseMode::Dynamic : BaseMode::Prescribed, /*of_base=*/true);
  c.axis = axis;
  return c;
}

// A joint coordinate's drive, `drive: {xc: {mode, ...}}`: `prescribed` and `dynamic` as a base
// coordinate's; `free` (integrated from the initial state, as with no drive) takes nothing else.
std::optional<BaseCoordinateSpec> parse_coordinate_drive(const Reader& r, Context& ctx) {
  r.expect_keys({"mode", "profile", "inertia", "damping", "stiffness", "servo"});
  const std::string mode = r.choice("mode", {"free", "prescribed", "dynamic"});
  if (mode == "free") {
    for (const char* key : {"profile", "inertia", "damping", "stiffness", "servo"}) {
      if (r.has(key))
        r.fail(key, "given",
               "a free coordinate has no drive: it starts at initial.q and initial.qd (set mode: "
               "prescribed or dynamic)");
    }
    return std::nullopt;
  }
  return parse_drive(r, ctx, mode == "dynamic" ? BaseMode::Dynamic : BaseMode::Prescribed,
                     /*of_base=*/false);
}

void add_base(ModelBuilder& b, const std::optional<Reader>& base, Context& ctx) {
  if (!base) return;
  base->expect_keys({"x", "y", "tilt", "spin", "spin_radius", "extent"});
  const std::pair<const char*, BaseAxis> axes[] = {
      {"x", BaseAxis::X}, {"y", BaseAxis::Y}, {"tilt", BaseAxis::Tilt}, {"spin", BaseAxis::Spin}};
  for (const auto& [key, axis] : axes) {
    if (auto c = base->optional_child(key))
      b.add_base_coordinate(parse_base_coordinate(*c, axis, ctx));
  }
}

AngleOptions parse_angle(const Reader& r) {
  AngleOptions a;
  a.reference = r.choice("reference", {"absolute", "relative"}, "absolute") == "relative"
                    ? AngleReference::Relative
                    : AngleReference::Absolute;
  a.sense = r.choice("sense", {"ccw", "cw"}, "ccw") == "cw" ? AngleSense::Clockwise
                                                            : AngleSense::CounterClockwise;
  a.offset = r.number("offset", 0.0);
  return a;
}

// The paper biped's parameters from a `builtin: paper-biped` map; its own contacts, their names
// prefixed as its model's, go to ctx.
PaperBipedParameters parse_paper_biped(const Reader& m,
                                       const std::optional<Reader>& base,
                                       Context& ctx,
                                       const std::string& prefix = "") {
  m.choice("builtin", {"paper-biped", "human-sagittal", "human-frontal", "skateboard-frontal"});
  PaperBipedParameters p;
  if (auto q = m.optional_child("parameters")) {
    q->expect_keys({"r", "l2", "l3", "k1", "k2", "k3", "I1", "I2", "I3", "m1", "m2", "m3", "g",
                    "ankle_actuators"});
    auto len = [&](const char* k, double d) {
      return q->number(k, d, positive, "must be > 0 (m)");
    };
    auto mass = [&](const char* k, double d) {
      return q->number(k, d, positive, "must be > 0 (kg)");
    };
    auto inertia = [&](const char* k, double d) {
      return q->number(k, d, non_negative, "must be >= 0 (kg m^2)");
    };
    p.r = q->number("r", p.r);
    p.l2 = len("l2", p.l2);
    p.l3 = len("l3", p.l3);
    p.k1 = len("k1", p.k1);
    p.k2 = len("k2", p.k2);
    p.k3 = len("k3", p.k3);
    p.I1 = inertia("I1", p.I1);
    p.I2 = inertia("I2", p.I2);
    p.I3 = inertia("I3", p.I3);
    p.m1 = mass("m1", p.m1);
    p.m2 = mass("m2", p.m2);
    p.m3 = mass("m3", p.m3);
    p.g = q->number("g", p.g, non_negative, "must be >= 0 (m/s^2)");
    p.ankle_actuators = q->flag("ankle_actuators", false);
  }
  if (base && base->has("spin_radius")) {
    base->fail("spin_radius", "given",
               "the paper biped takes its axis distance from model.parameters.r");
  }
  if (m.has("body_contacts")) {
    BodyContactFriction friction;
    bool wanted = true;
    if (m.node()["body_contacts"].IsMap()) {
      const Reader bc = m.child("body_contacts");
      bc.expect_keys({"friction", "limb_friction"});
      friction.platform = bc.number("friction", friction.platform, non_negative, "must be >= 0");
      friction.limbs = bc.number("limb_friction", friction.limbs, non_negative, "must be >= 0");
    } else {
      wanted = m.flag("body_contacts", false);
    }
    if (wanted) {
      for (ContactSpec& c : paper_biped_body_contacts(p, friction, prefix))
        ctx.model_contacts.push_back(std::move(c));
    }
  }
  return p;
}

// A joint of a described tree: revolute to a parent, or a root joint to the base with all of
// (x, y, angle), a subset (`coordinates: {x: xc}`: the others fixed at `at` and `offset`), or
// none (`type: fixed`).
void parse_joint(ModelBuilder& b, const Reader& j, Context& ctx) {
  j.expect_keys({"type", "parent", "child", "parent_point", "child_point", "coordinate",
                 "coordinates", "reference", "sense", "offset", "at", "drive"});
  // `drive: {coordinate: {mode, ...}}`, for the coordinates this joint adds
  const auto add_drives = [&](const std::vector<std::string>& own) {
    const auto d = j.optional_child("drive");
    if (!d) return;
    std::string list;
    for (const std::string& o : own) list += (list.empty() ? "" : ", ") + o;
    for (const auto& [coordinate, spec] : d->entries()) {
      if (std::find(own.begin(), own.end(), coordinate) == own.end()) {
        d->fail(coordinate, "given",
                "a joint drives its own coordinates: " + (list.empty() ? "none" : list));
      }
      if (auto drive = parse_coordinate_drive(spec, ctx)) b.drive_coordinate(coordinate, *drive);
    }
  };
  const std::string type = j.choice("type", {"revolute", "floating", "fixed"});
  const AngleOptions angle = parse_angle(j);
  const Vector2 child_point = j.vector2("child_point", Vector2::Zero());
  if (type == "revolute") {
    for (const char* key : {"coordinates", "at"}) {
      if (j.has(key)) j.fail(key, "given", "a revolute joint has one `coordinate` and no `at`");
    }
    b.add_revolute(j.text("parent"), j.text("child"), j.vector2("parent_point", Vector2::Zero()),
                   child_point, j.text("coordinate"), angle);
    add_drives({j.text("coordinate")});
    return;
  }
  if (j.has("parent") || j.has("coordinate")) {
    j.fail(j.has("parent") ? "parent" : "coordinate", "given",
           "a " + type + " joint joins its child to the base, with `coordinates`");
  }
  std::string x, y, a;
  if (type == "floating") {
    if (!j.has("coordinates"))
      j.fail("coordinates", "missing", "[x, y, angle] or {x:, y:, angle:}");
    if (j.node()["coordinates"].IsMap()) {
      const Reader c = j.child("coordinates");
      c.expect_keys({"x", "y", "angle"});
      x = c.text("x", "");
      y = c.text("y", "");
      a = c.text("angle", "");
      if (x.empty() && y.empty() && a.empty())
        j.fail("coordinates", "{}", "name at least one of x, y, angle (or use type: fixed)");
    } else {
      const auto names = j.texts("coordinates");
      if (names.size() != 3)
        j.fail("coordinates", std::to_string(names.size()) + " names",
               "expected [x, y, angle], or a map of some of them");
      x = names[0];
      y = names[1];
      a = names[2];
    }
  } else if (j.has("coordinates")) {
    j.fail("coordinates", "given", "a fixed joint has none (use type: floating for some)");
  }
  const bool every = !x.empty() && !y.empty() && !a.empty();
  if (every && j.has("at")) j.fail("at", "given", "only a joint with fixed coordinates takes one");
  b.add_planar(j.text("child"), x, y, a, child_point, angle, j.vector2("at", Vector2::Zero()));
  std::vector<std::string> own;
  for (const std::string* name : {&x, &y, &a})
    if (!name->empty()) own.push_back(*name);
  add_drives(own);
}

// The bodies, joints, points and actuators of a described tree, added to `b`.
void parse_tree(ModelBuilder& b, const Reader& m, Context& ctx) {
  for (const Reader& body : m.list("bodies", true)) {
    body.expect_keys({"name", "mass", "inertia", "inertia_vertical", "com"});
    BodySpec s;
    s.name = body.text("name");
    s.mass = body.number("mass", std::nullopt, non_negative, "must be >= 0 (kg)");
    s.inertia = body.number("inertia", 0.0, non_negative, "must be >= 0 (kg m^2)");
    if (body.has("inertia_vertical")) {
      s.inertia_vertical =
          body.number("inertia_vertical", std::nullopt, non_negative, "must be >= 0");
    }
    s.com = body.vector2("com", Vector2::Zero());
    b.add_body(s);
  }
  for (const Reader& j : m.list("joints", true)) parse_joint(b, j, ctx);
  for (const Reader& pt : m.list("points")) {
    pt.expect_keys({"name", "body", "at"});
    b.add_point(pt.text("name"), pt.text("body"), pt.vector2("at"));
  }
  for (const Reader& a : m.list("actuators")) {
    a.expect_keys({"name", "body", "reaction", "sense"});
    b.add_actuator({a.text("name"), a.text("body"), a.text("reaction", ""),
                    a.choice("sense", {"ccw", "cw"}, "ccw") == "cw"
                        ? AngleSense::Clockwise
                        : AngleSense::CounterClockwise});
  }
}

bool is_human(const std::string& builtin) {
  return builtin == "human-sagittal" || builtin == "human-frontal";
}

// `builtin: human-sagittal` or `human-frontal`: the parameters, and its contacts (feet, the
// sagittal model's knee stop) into ctx
HumanParameters parse_human(const Reader& m, Context& ctx, const std::string& prefix = "") {
  HumanParameters p;
  if (auto q = m.optional_child("parameters")) {
    q->expect_keys({"height", "mass", "g", "friction", "knee_limit", "joint_actuators"});
    p.height = q->number("height", p.height);
    p.mass = q->number("mass", p.mass);
    p.gravity = q->number("g", p.gravity, non_negative, "must be >= 0 (m/s^2)");
    p.friction = q->number("friction", p.friction, non_negative, "must be >= 0");
    p.knee_limit = q->number("knee_limit", p.knee_limit);
    p.joint_actuators = q->flag("joint_actuators", p.joint_actuators);
    located(*q, q->has("height") ? "height" : (q->has("mass") ? "mass" : "g"),
            [&] { human_sagittal_segments(p, q->path()); });
  }
  const bool frontal = m.text("builtin") == "human-frontal";
  for (ContactSpec& c :
       frontal ? human_frontal_contacts(p, prefix) : human_sagittal_contacts(p, prefix))
    ctx.model_contacts.push_back(c);
  return p;
}

// `subsystems:`, a list of trees on the base, each a built-in model or described: one model,
// coupled only by the contacts. A built-in model's names are prefixed by its subsystem's name
// and a slash (rider2/th1), so that it can be listed twice; a described tree's are its own.
ModelBuilder parse_subsystems(const Reader& root,
                              const std::optional<Reader>& base,
                              Context& ctx,
                              std::vector<std::string>& names) {
  const std::vector<Reader> list = root.list("subsystems", true);
  if (list.empty()) root.fail("subsystems", "[]", "list at least one subsystem");
  ModelBuilder b(root.text("name", "model"), "platform");
  std::optional<PaperBipedParameters> first;  // the built-ins share the axis and gravity
  std::optional<HumanParameters> first_human;
  for (const Reader& sub : list) {
    const std::string name = sub.text("name");
    if (std::find(names.begin(), names.end(), name) != names.end())
      sub.fail("name", name, "is the name of another subsystem; names must be unique");
    names.push_back(name);
    if (sub.has("builtin") && is_human(sub.text("builtin"))) {
      sub.expect_keys({"name", "builtin", "parameters"});
      const HumanParameters p = parse_human(sub, ctx, name + "/");
      if (!first_human) {
        first_human = p;
        if (!first) b.set_gravity(p.gravity);
      }
      if (sub.text("builtin") == "human-frontal") {
        add_human_frontal(b, p, name + "/");
      } else {
        add_human_sagittal(b, p, name + "/");
      }
    } else if (sub.has("builtin")) {
      sub.expect_keys({"name", "builtin", "parameters", "body_contacts"});
      const PaperBipedParameters p = parse_paper_biped(sub, base, ctx, name + "/");
      if (first && (p.r != first->r || p.g != first->g)) {
        sub.fail("parameters", "r = " + std::to_string(p.r) + ", g = " + std::to_string(p.g),
                 "every built-in on one platform shares its axis distance r and gravity g");
      }
      if (!first) {
        first = p;
        b.set_gravity(p.g).set_spin_radius(p.r);
      }
      add_paper_biped(b, p, name + "/");
    } else {
      sub.expect_keys({"name", "bodies", "joints", "points", "actuators"});
      parse_tree(b, sub, ctx);
    }
  }
  if (!first && base) b.set_spin_radius(base->number("spin_radius", 0.0));
  if (const auto g = root.optional_child("world")) {
    g->expect_keys({"gravity"});
    if (first || first_human)
      g->fail("gravity", "given", "a built-in model sets gravity (its parameters.g)");
    b.set_gravity(g->number("gravity", 9.81, non_negative, "must be >= 0 (m/s^2)"));
  }
  return b;
}

Model parse_model(const Reader& root, Context& ctx, std::vector<std::string>& subsystems) {
  const auto base = root.optional_child("base");
  if (root.has("subsystems")) {
    if (root.has("model")) root.fail("model", "given", "give `model` or `subsystems`, not both");
    ModelBuilder b = parse_subsystems(root, base, ctx, subsystems);
    add_base(b, base, ctx);
    try {
      return b.build();
    } catch (const InputError& e) {
      throw InputError(root.where("subsystems") + ": " + e.what());
    }
  }
  const Reader m = root.child("model");
  if (m.has("builtin") && is_human(m.text("builtin"))) {
    m.expect_keys({"builtin", "parameters"});
    const HumanParameters p = parse_human(m, ctx);
    const std::string which = m.text("builtin");
    ModelBuilder b(which, "platform");
    b.set_gravity(p.gravity);
    if (base) b.set_spin_radius(base->number("spin_radius", 0.0));
    if (which == "human-frontal") {
      add_human_frontal(b, p);
    } else {
      add_human_sagittal(b, p);
    }
    add_base(b, base, ctx);
    return b.build();
  }
  if (m.has("builtin") && m.text("builtin") == "skateboard-frontal") {
    m.expect_keys({"builtin", "rider", "parameters"});
    m.choice("rider", {"rigid"}, "rigid");
    SkateboardParameters p;
    using S = SkateboardParameters;
    const std::pair<const char*, double S::*> fields[] = {
        {"rider_mass", &S::rider_mass},
        {"rider_com_height", &S::rider_com_height},
        {"rider_inertia", &S::rider_inertia},
        {"board_mass", &S::board_mass},
        {"board_inertia", &S::board_inertia},
        {"deck_height", &S::deck_height},
        {"truck_stiffness", &S::truck_stiffness},
        {"truck_damping", &S::truck_damping},
        {"pivot_angle", &S::pivot_angle},
        {"wheelbase", &S::wheelbase},
        {"speed", &S::speed},
        {"g", &S::gravity}};
    if (auto q = m.optional_child("parameters")) {
      std::vector<std::string> keys;
      for (const auto& field : fields) keys.emplace_back(field.first);
      q->expect_keys(keys);
      for (const auto& [key, member] : fields) p.*member = q->number(key, p.*member);
      located(m, "parameters", [&] { check_skateboard(p, q->path()); });
    } else {
      check_skateboard(p, m.path() + ".parameters");
    }
    if (base) root.fail("base", "given", "the skateboard rolls on the ground; it takes no base");
    ModelBuilder b("skateboard-frontal", "ground");
    add_skateboard_frontal(b, p);
    return b.build();
  }
  if (m.has("builtin")) {
    m.expect_keys({"builtin", "parameters", "body_contacts"});
    ModelBuilder b = paper_biped_builder(parse_paper_biped(m, base, ctx));
    add_base(b, base, ctx);
    return b.build();
  }
  m.expect_keys({"name", "base_name", "gravity", "bodies", "joints", "points", "actuators"});
  ModelBuilder b(m.text("name", "model"), m.text("base_name", "platform"));
  b.set_gravity(m.number("gravity", 9.81, non_negative, "must be >= 0 (m/s^2)"));
  if (base) b.set_spin_radius(base->number("spin_radius", 0.0));
  parse_tree(b, m, ctx);
  add_base(b, base, ctx);
  try {
    return b.build();
  } catch (const InputError& e) {
    throw InputError(m.where() + ": " + e.what());
  }
}

// ---- contacts ----------------------------------------------------------------------------------

// The platform's surface y = 0 spans base.extent (x in the base frame, m): a contact on it
// (surface the base, normal +y, at y = 0) whose own extent is unbounded (the default) ends there.
void apply_base_extent(const Reader& root, std::vector<ContactSpec>& contacts) {
  const auto base = root.optional_child("base");
  if (!base || !base->has("extent")) return;
  const Vector2 e = base->vector2("extent");
  if (!(e[0] < e[1])) {
    base->fail("extent", "[" + std::to_string(e[0]) + ", " + std::to_string(e[1]) + "]",
               "[x_min, x_max] with x_min < x_max (m, the platform's surface in its frame)");
  }
  for (ContactSpec& c : contacts) {
    const bool bounded = std::isfinite(c.extent[0]) || std::isfinite(c.extent[1]);
    if (bounded || !c.surface.empty() || c.normal != Vector2::UnitY() || c.base_point[1] != 0.0)
      continue;
    if (c.base_point[0] < e[0] || c.base_point[0] > e[1]) {
      base->fail("extent", "[" + std::to_string(e[0]) + ", " + std::to_string(e[1]) + "]",
                 "contact " + c.name + " is at x = " + std::to_string(c.base_point[0]) +
                     ", off the platform");
    }
    c.extent = {e[0] - c.base_point[0], e[1] - c.base_point[0]};
  }
}

std::vector<ContactSpec> parse_contacts(const Reader& root, const Context& ctx) {
  std::vector<ContactSpec> out;
  for (const Reader& c : root.list("contacts")) {
    c.expect_keys({"name", "point", "surface", "at", "normal", "friction_static",
                   "friction_kinetic", "mode", "unilateral", "extent", "restitution", "compliance",
                   "wheel"});
    ContactSpec s;
    s.name = c.text("name");
    s.point = c.text("point", s.name);
    if (c.has("surface")) s.surface = c.text("surface");
    s.normal = c.vector2("normal", Vector2::UnitY());
    s.friction_static = c.number("friction_static", 1.0, non_negative, "must be >= 0");
    s.friction_kinetic =
        c.number("friction_kinetic", s.friction_static, non_negative, "must be >= 0");
    const std::string mode = c.choice("mode", {"stuck", "sliding", "separated"}, "stuck");
    s.mode = mode == "stuck"     ? ContactMode::Stuck
             : mode == "sliding" ? ContactMode::Sliding
                                 : ContactMode::Separated;
    // where a stuck contact holds its point is the file's to say; a separated one touches down
    // wherever it lands (at only sets the surface's line and where its extent is measured from)
    s.base_point =
        s.mode == ContactMode::Stuck ? c.vector2("at") : c.vector2("at", Vector2::Zero());
    s.unilateral = c.flag("unilateral", true);
    s.restitution = c.number(
        "restitution", 0.0, [](double e) { return e >= 0.0 && e <= 1.0; },
        "must be in [0, 1] (0: plastic)");
    if (const auto k = c.optional_child("compliance")) {
      k->expect_keys({"law", "stiffness", "damping", "exponent", "friction_velocity"});
      Compliance law;
      const bool hunt_crossley =
          k->choice("law", {"spring-damper", "hunt-crossley"}, "spring-damper") == "hunt-crossley";
      law.law = hunt_crossley ? Compliance::Law::HuntCrossley : Compliance::Law::SpringDamper;
      law.stiffness = k->number("stiffness", std::nullopt, positive, "must be > 0");
      law.damping = k->number("damping", 0.0, non_negative, "must be >= 0");
      law.exponent = k->number(
          "exponent", hunt_crossley ? 1.5 : 1.0, [](double p) { return p >= 1.0; }, "must be >= 1");
      law.friction_velocity = k->number("friction_velocity", 1e-4, positive, "must be > 0 (m/s)");
      s.compliance = law;
    }
    if (c.has("extent")) {
      s.extent = c.vector2("extent");
      if (!(s.extent[0] < s.extent[1] && s.extent[0] <= 0.0 && s.extent[1] >= 0.0))
        c.fail("extent",
               "[" + std::to_string(s.extent[0]) + ", " + std::to_string(s.extent[1]) + "]",
               "[start, end] with start < end and start <= 0 <= end (m along the surface from "
               "'at')");
    }
    if (const auto w = c.optional_child("wheel")) {
      w->expect_keys({"radius", "rolling_resistance"});
      s.radius = w->number("radius", std::nullopt, positive, "a wheel's radius must be > 0 (m)");
      s.rolling_resistance = w->number("rolling_resistance", 0.0, non_negative,
                                       "must be >= 0 (the moment's bound over R lambda_n)");
      if (s.rolling_resistance > 0.0 && c.has("compliance"))
        w->fail("rolling_resistance", "given",
                "a compliant contact has no mode to hold the wheel with; use a rigid one");
    }
    out.push_back(s);
  }
  // a built-in model's own contacts (the biped's body contacts) follow the file's; a file's
  // contact of the same name replaces the model's
  for (const ContactSpec& m : ctx.model_contacts) {
    const bool replaced =
        std::any_of(out.begin(), out.end(), [&](const ContactSpec& c) { return c.name == m.name; });
    if (replaced) continue;
    out.push_back(m);
  }
  apply_base_extent(root, out);
  return out;
}

// ---- controllers -------------------------------------------------------------------------------

// type: sensory (control/sensory.hpp)
std::unique_ptr<Controller> parse_sensory(const Reader& r,
                                          const Model& model,
                                          Context& ctx,
                                          const SimulationOptions& run) {
  r.expect_keys(
      {"type", "actuator", "body", "kp", "kd", "upright", "channels", "passive", "deficit"});
  SensorySpec spec;
  spec.actuator = r.text("actuator");
  spec.body = r.text("body", "");
  spec.kp = r.number("kp", std::nullopt, non_negative, "must be >= 0 (N m/rad)");
  spec.kd = r.number("kd", 0.0, non_negative, "must be >= 0 (N m s/rad)");
  spec.upright = r.number("upright", 0.0);
  const Reader channels = r.child("channels");
  channels.expect_keys({"vestibular", "proprioceptive", "visual"});
  for (int c = 0; c < kChannels; ++c) {
    const char* name = to_string(Channel(c));
    const auto ch = channels.optional_child(name);
    if (!ch) continue;
    ch->expect_keys(c == static_cast<int>(Channel::Visual)
                        ? std::vector<std::string>{"weight", "delay", "noise", "scene"}
                        : std::vector<std::string>{"weight", "delay", "noise"});
    ChannelSpec& spec_c = spec.channels[static_cast<std::size_t>(c)];
    spec_c.weight = ch->number("weight", 1.0, non_negative, "must be >= 0");
    spec_c.delay = ch->number("delay", 0.0, non_negative, "must be >= 0 (s)");
    if (auto noise = ch->optional_child("noise")) {
      noise->expect_keys({"psd", "corner", "step", "seed"});
      spec_c.noise.psd = noise->number("psd", std::nullopt, positive, "must be > 0 (units^2/Hz)");
      spec_c.noise.corner =
          noise->number("corner", 0.0, non_negative, "must be >= 0 (Hz; 0: white)");
      spec_c.noise.step = noise->number("step", 1e-3, positive, "must be > 0 (s)");
      spec_c.noise.seed = static_cast<std::uint64_t>(noise->number(
          "seed", 1.0, [](double v) { return v >= 0 && v < 9e15 && v == std::floor(v); },
          "must be a whole number >= 0"));
    }
    if (auto scene = ch->optional_child("scene")) spec.scene = parse_profile(*scene, ctx);
  }
  if (auto passive = r.optional_child("passive")) {
    passive->expect_keys({"coordinate", "stiffness", "damping"});
    spec.passive_coordinate = passive->text("coordinate");
    spec.stiffness = passive->number("stiffness", 0.0, non_negative, "must be >= 0 (N m/rad)");
    spec.damping = passive->number("damping", 0.0, non_negative, "must be >= 0 (N m s/rad)");
  }
  if (r.has("deficit")) {
    const std::vector<std::string> deficits = r.node()["deficit"].IsSequence()
                                                  ? r.texts("deficit")
                                                  : std::vector<std::string>{r.text("deficit")};
    for (const std::string& d : deficits)
      located(r, "deficit", [&] { apply_deficit(d, spec, r.path() + ".deficit"); });
  }
  return located(r, "type", [&] {
    return std::make_unique<SensoryFeedback>(model, spec, run.start_time, run.end_time);
  });
}

std::unique_ptr<Controller> parse_one_controller(const Reader& r, const Model& model) {
  const std::string type =
      r.choice("type", {"none", "hip-pd", "coactivation", "linear", "ankle-pd", "sensory"});
  const int n = model.num_coordinates(), nu = model.num_actuators();
  if (type == "none") {
    r.expect_keys({"type"});
    return std::make_unique<ZeroController>();
  }
  if (type == "hip-pd") {
    r.expect_keys({"type", "kp", "kd", "subsystem"});
    const double kp = r.number("kp", 400.0), kd = r.number("kd", 40.0);
    const std::string prefix = r.has("subsystem") ? r.text("subsystem") + "/" : "";
    return located(r, r.has("subsystem") ? "subsystem" : "type",
                   [&] { return paper_hip_pd(model, kp, kd, prefix); });
  }
  if (type == "ankle-pd") {
    r.expect_keys({"type", "actuator", "coordinate", "kp", "kd", "upright", "reference"});
    const PaperBipedControlNames biped;
    const std::string actuator = r.text("actuator", biped.stance_ankle),
                      coordinate = r.text("coordinate", biped.stance_leg);
    const double kp = r.number("kp", std::nullopt, non_negative, "must be >= 0 (N m/rad)");
    const double kd = r.number("kd", 0.0, non_negative, "must be >= 0 (N m s/rad)");
    const double upright = r.number("upright", std::numbers::pi);
    const bool gi = r.choice("reference", {"gravito-inertial", "vertical"}, "gravito-inertial") ==
                    "gravito-inertial";
    return located(r, "actuator", [&] {
      return std::make_unique<GravitoInertialAnklePd>(model, actuator, coordinate, kp, kd, upright,
                                                      gi);
    });
  }
  Eigen::MatrixXd Kp = Eigen::MatrixXd::Zero(nu, n), Kd = Eigen::MatrixXd::Zero(nu, n);
  Eigen::VectorXd reference = Eigen::VectorXd::Zero(n), offset = Eigen::VectorXd::Zero(nu);
  if (auto ref = r.optional_child("reference")) {
    for (const auto& [key, value] : ref->entries()) {
      const std::string& name = key;  // a lambda cannot capture a structured binding (clang 14)
      const int k = located(*ref, name,
                            [&] { return model.coordinate_index(name, ref->path() + "." + name); });
      reference[k] = value.as_number();
    }
  }
  if (type == "coactivation") {
    // U = -K E'(Theta - Theta*) - L E' Thetad, E the actuator map on the listed coordinates
    r.expect_keys({"type", "actuators", "coordinates", "K", "L", "reference", "delay"});
    const PaperBipedControlNames biped;
    const auto actuators = r.has("actuators") ? r.texts("actuators") : biped.hip_actuators;
    const auto coordinates = r.has("coordinates") ? r.texts("coordinates") : biped.link_angles;
    const auto K = r.numbers("K"), L = r.numbers("L");
    if (K.size() != actuators.size())
      r.fail("K", std::to_string(K.size()) + " entries",
             "expected one per actuator (" + std::to_string(actuators.size()) + ")");
    if (L.size() != actuators.size())
      r.fail("L", std::to_string(L.size()) + " entries",
             "expected one per actuator (" + std::to_string(actuators.size()) + ")");
    for (std::size_t a = 0; a < actuators.size(); ++a) {
      const int ia = located(r, "actuators", [&] {
        return model.actuator_index(actuators[a], r.path() + ".actuators");
      });
      for (const auto& c : coordinates) {
        const int k = located(r, "coordinates",
                              [&] { return model.coordinate_index(c, r.path() + ".coordinates"); });
        const double E = model.actuator_map()(k, ia);
        Kp(ia, k) = K[a] * E;
        Kd(ia, k) = L[a] * E;
      }
    }
  } else {  // linear
    r.expect_keys({"type", "gains", "reference", "offset", "delay"});
    for (const Reader& g : r.list("gains", true)) {
      g.expect_keys({"actuator", "coordinate", "kp", "kd"});
      const std::string an = g.text("actuator"), cn = g.text("coordinate");
      const int ia =
          located(g, "actuator", [&] { return model.actuator_index(an, g.path() + ".actuator"); });
      const int k = located(g, "coordinate",
                            [&] { return model.coordinate_index(cn, g.path() + ".coordinate"); });
      Kp(ia, k) += g.number("kp", 0.0);
      Kd(ia, k) += g.number("kd", 0.0);
    }
    if (auto off = r.optional_child("offset")) {
      for (const auto& [key, value] : off->entries()) {
        const std::string& name = key;  // a lambda cannot capture a structured binding (clang 14)
        const int ia = located(
            *off, name, [&] { return model.actuator_index(name, off->path() + "." + name); });
        offset[ia] = value.as_number();
      }
    }
  }
  const double delay = r.number("delay", 0.0, non_negative, "must be >= 0 (s)");
  return located(r, r.has("delay") ? "delay" : "type", [&] {
    return std::make_unique<LinearFeedback>(model, Kp, Kd, reference, offset, delay);
  });
}

std::unique_ptr<Controller> parse_controller(const Reader& root,
                                             const Model& model,
                                             Context& ctx,
                                             const SimulationOptions& run) {
  auto one = [&](const Reader& c) {
    if (c.has("type") && c.text("type") == "sensory") return parse_sensory(c, model, ctx, run);
    return parse_one_controller(c, model);
  };
  if (!root.has("controller")) return std::make_unique<ZeroController>();
  if (root.node()["controller"].IsSequence()) {
    std::vector<std::unique_ptr<Controller>> parts;
    for (const Reader& c : root.list("controller")) parts.push_back(one(c));
    return std::make_unique<SumController>(std::move(parts));
  }
  return one(root.child("controller"));
}

// ---- simulation --------------------------------------------------------------------------------

SimulationOptions parse_simulation(const Reader& root, SystemOptions& system) {
  SimulationOptions o;
  system.energy_accounting = true;
  system.friction_check = SystemOptions::FrictionCheck::Total;
  const auto s = root.optional_child("simulation");
  if (!s) return o;
  s->expect_keys({"start_time", "end_time", "output_interval", "integrator", "rtol", "atol",
                  "max_step", "step", "max_steps", "baumgarte", "erk_method", "energy_accounting",
                  "friction_check", "stop_when", "max_samples"});
  o.start_time = s->number("start_time", 0.0);
  o.max_samples = s->number(
      "max_samples", 1e6, [](double v) { return v >= 1.0 && v <= 1e12; },
      "must be in [1, 1e12] (samples a run may record; --allow-large lifts the limit)");
  o.end_time = s->number(
      "end_time", 10.0, [&](double v) { return v > o.start_time; }, "must be > start_time (s)");
  o.output_interval = s->number("output_interval", 0.01, positive, "must be > 0 (s)");
  o.integrator.kind = integrator_from_string(
      s->choice("integrator", {"cvode-bdf", "cvode-adams", "arkode-erk", "rk4"}, "cvode-bdf"), "");
  o.integrator.relative_tolerance = s->number("rtol", 1e-8, positive, "must be > 0");
  o.integrator.absolute_tolerance = s->number("atol", 1e-10, positive, "must be > 0");
  o.integrator.erk_method = erk_method_from_string(
      s->choice("erk_method", {"verner-6-5", "dormand-prince-5-4", "fehlberg-7-8"}, "verner-6-5"),
      "");
  o.integrator.max_step = s->number("max_step", 0.0, non_negative, "must be >= 0 (0: no limit)");
  o.integrator.fixed_step = s->number("step", 1e-3, positive, "must be > 0 (s)");
  o.integrator.max_steps = static_cast<long>(s->number(
      "max_steps", 1e5, [](double v) { return v >= 1 && v <= 1e12; }, "must be in [1, 1e12]"));
  system.baumgarte = s->number("baumgarte", 10.0, non_negative, "must be >= 0 (1/s)");
  system.energy_accounting = s->flag("energy_accounting", true);
  system.friction_check = s->choice("friction_check", {"total", "in-plane"}, "total") == "total"
                              ? SystemOptions::FrictionCheck::Total
                              : SystemOptions::FrictionCheck::InPlane;
  for (const Reader& c : s->list("stop_when")) {
    c.expect_keys({"column", "below", "above"});
    StopCondition stop;
    stop.column = c.text("column");
    if (!c.has("below") && !c.has("above")) {
      c.fail("below", "missing", "a stop condition needs `below`, `above` or both");
    }
    if (c.has("below")) stop.below = c.number("below");
    if (c.has("above")) stop.above = c.number("above");
    o.stop_when.push_back(stop);
  }
  return o;
}

// What `run` would reject at its first evaluation, found while loading (so that `check` finds
// it too): non-finite values, a coordinate that moves no mass, contacts whose rows are
// singular, starting modes of which no combination is consistent.
void check_initial_evaluation(const Scenario& s, const std::string& where) {
  const System& system = *s.system;
  const Eigen::VectorXd x = s.initial_state();
  for (int i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i])) {
      const int nd = static_cast<int>(system.dynamic_coordinates().size());
      const std::string what = i < 2 * nd ? system.model()
                                                    .coordinates()[static_cast<std::size_t>(
                                                        system.dynamic_coordinates()[i % nd])]
                                                    .name +
                                                (i < nd ? "" : "d")
                                          : "a servo integral";
      throw InputError(where + ": initial." + (i < nd ? "q." : "qd.") + what + " = " +
                       std::to_string(x[i]) + ": must be finite");
    }
  }
  Workspace ws = system.make_workspace();
  Eigen::VectorXd xdot(x.size());
  const double t0 = s.simulation.start_time;
  if (!system.derivative(t0, x.data(), xdot.data(), ws)) {
    const Model& model = system.model();
    if (ws.status == SolveStatus::MassMatrixNotPositiveDefinite) {
      const MatrixN& M = mass_matrix(model, ws.data);
      std::string names;
      for (const int k : system.dynamic_coordinates()) {
        if (!(M(k, k) > 0.0)) names += (names.empty() ? "" : ", ") + model.coordinates()[k].name;
      }
      throw InputError(where + ": the mass matrix at the start is singular: " +
                       (names.empty() ? std::string("its coordinates move no independent mass")
                                      : "coordinate " + names + " moves no mass or inertia") +
                       " (give the bodies mass, inertia, or fix the coordinate)");
    }
    if (ws.status == SolveStatus::ConstraintsSingular) {
      throw InputError(where +
                       ": the contacts' constraint rows are singular at the start (a "
                       "sliding contact with no consistent normal force, or contacts "
                       "that fix nothing)");
    }
    throw InputError(where +
                     ": the dynamics at the start are not finite (a profile, a "
                     "parameter or an initial value too large?)");
  }
  Eigen::VectorXd probe = x;
  try {
    resolve_initial_modes(system, ws, t0, probe);  // throws when no modes are consistent
  } catch (const InputError& e) {
    throw InputError(where + ": " + e.what());
  }
}

}  // namespace

ScenarioFile parse_scenario(const std::string& text,
                            const std::string& source,
                            const std::vector<std::string>& overrides) {
  YAML::Node root_node = io::load_one_document(text, source);
  if (!root_node.IsMap())
    throw InputError(source + ": a scenario file is a YAML map (name:, model:, ...)");
  auto origins = std::make_shared<io::OverrideOrigins>();
  for (const auto& o : overrides) io::apply_override(root_node, o, origins.get());
  io::check_structure(root_node, source);

  ScenarioFile out;
  out.source = source;
  Context ctx;
  ctx.directory = std::filesystem::path(source).parent_path().string();
  const Reader root(root_node, "", source, &out.resolved, origins);
  root.expect_keys({"name", "description", "model", "subsystems", "world", "base", "contacts",
                    "controller", "initial", "simulation", "outputs"});
  Scenario& s = out.scenario;
  s.name = root.text("name", std::filesystem::path(source).stem().string());
  s.description = root.text("description", "");

  std::vector<std::string> subsystems;
  Model model = parse_model(root, ctx, subsystems);
  const auto contacts = parse_contacts(root, ctx);
  SystemOptions system_options;
  s.simulation = parse_simulation(root, system_options);
  auto controller = parse_controller(root, model, ctx, s.simulation);

  // initial state: base coordinates from their profiles, body coordinates from the file
  const int n = model.num_coordinates();
  s.q0 = Eigen::VectorXd::Zero(n);
  s.qd0 = Eigen::VectorXd::Zero(n);
  apply_base_profiles(model, s.simulation.start_time, s.q0, s.qd0);
  bool project = false;
  double tolerance = 1e-9;
  if (auto init = root.optional_child("initial")) {
    init->expect_keys({"q", "qd", "project", "tolerance", "history"});
    for (const char* key : {"q", "qd"}) {
      const auto values = init->optional_child(key);
      if (!values) continue;
      for (const auto& [given, value] : values->entries()) {
        const std::string& name = given;  // a lambda cannot capture a structured binding (clang 14)
        const int k = located(*values, name, [&] {
          return model.coordinate_index(name, values->path() + "." + name);
        });
        const Coordinate& c = model.coordinates()[k];
        if (c.is_base) {
          values->fail(name, "given",
                       "a base coordinate starts on its profile; change base." +
                           std::string(c.name == "beta" ? "spin" : c.name) + ".profile instead");
        }
        // a dynamic drive without a servo is a spring and damper: its profile only starts it
        const bool spring = c.base >= 0 && [&] {
          const BaseCoordinateSpec& d = model.base_coordinates()[c.base].spec;
          return d.mode == BaseMode::Dynamic && d.servo.gain == 0.0;
        }();
        if (c.base >= 0 && !spring) {
          values->fail(name, "given",
                       "a driven coordinate starts on its profile; change its drive's profile "
                       "instead");
        }
        (std::string(key) == "q" ? s.q0 : s.qd0)[k] = value.as_number();
      }
    }
    project = init->flag("project", false);
    tolerance = init->number("tolerance", 1e-9, positive, "must be > 0 (m, m/s)");
    // delayed feedback: the past before the start, per body coordinate (docs/senses.md)
    if (auto history = init->optional_child("history")) {
      if (controller->delays().empty()) {
        init->fail("history", "given",
                   "the controller reads no delayed signal, so the run has no past to give");
      }
      for (const auto& [given, profile] : history->entries()) {
        const std::string& name = given;  // a lambda cannot capture a structured binding (clang 14)
        const int k = located(*history, name, [&] {
          return model.coordinate_index(name, history->path() + "." + name);
        });
        const Coordinate& c = model.coordinates()[k];
        if (c.is_base || c.base >= 0) {
          history->fail(name, "given",
                        "a base or driven coordinate's past is not integrated; give the past of "
                        "a body coordinate");
        }
        s.simulation.initial_history.push_back({k, parse_profile(profile, ctx)});
      }
    }
  }
  try {
    s.system =
        std::make_unique<System>(std::move(model), contacts, std::move(controller), system_options);
  } catch (const InputError& e) {
    throw InputError(root.where("contacts") + ": " + e.what());
  }
  if (project) {
    project_onto_constraints(*s.system, s.q0, s.qd0);
  } else {
    const ConstraintResidual r = constraint_residual(*s.system, s.q0, s.qd0);
    if (r.position > tolerance || r.velocity > tolerance) {
      std::ostringstream msg;
      msg << root.where("initial") << ": initial = the state given: violates the contacts by "
          << r.position << " m / " << r.velocity << " m/s (tolerance " << tolerance << "; "
          << r.detail << "); correct initial.q and initial.qd, or set initial.project: true";
      throw InputError(msg.str());
    }
  }
  check_initial_evaluation(s, root.where("initial"));
  {
    // the sample limit depends on `--allow-large`: run and check apply it themselves
    SimulationOptions unlimited = s.simulation;
    unlimited.max_samples = 0.0;
    try {
      check_simulation_options(*s.system, unlimited);
    } catch (const InputError& e) {
      throw InputError(root.where("simulation") + ": " + e.what());
    }
  }
  for (int k = 0; k < n; ++k) {
    out.resolved["initial"]["q"][s.system->model().coordinates()[k].name] = s.q0[k];
    out.resolved["initial"]["qd"][s.system->model().coordinates()[k].name] = s.qd0[k];
  }

  if (auto o = root.optional_child("outputs")) {
    o->expect_keys({"csv", "summary", "report"});
    out.outputs.csv = o->flag("csv", true);
    out.outputs.summary = o->flag("summary", true);
    out.outputs.report = o->flag("report", true);
  }
  out.disturbance_period = ctx.disturbance_period;
  out.warnings = ctx.warnings;
  return out;
}

std::string scenario_with_linear_feedback(const std::string& text,
                                          const std::vector<std::string>& overrides,
                                          const Model& model,
                                          const Eigen::MatrixXd& kp,
                                          const Eigen::MatrixXd& kd,
                                          const Eigen::VectorXd& reference) {
  YAML::Node root = YAML::Load(text);
  for (const auto& o : overrides) io::apply_override(root, o);
  YAML::Node feedback;
  feedback["type"] = "linear";
  for (int a = 0; a < model.num_actuators(); ++a) {
    for (int c = 0; c < model.num_coordinates(); ++c) {
      if (kp(a, c) == 0.0 && kd(a, c) == 0.0) continue;
      YAML::Node g;
      g["actuator"] = model.actuators()[a].name;
      g["coordinate"] = model.coordinates()[c].name;
      g["kp"] = kp(a, c);
      g["kd"] = kd(a, c);
      feedback["gains"].push_back(g);
    }
  }
  for (int c = 0; c < model.num_body_coordinates(); ++c) {
    feedback["reference"][model.coordinates()[c].name] = reference[c];
    // the designed feedback is local: the run starts at the equilibrium it was designed about
    root["initial"]["q"][model.coordinates()[c].name] = reference[c];
  }
  // copies, not references: yaml-cpp's nodes alias, and a controller pushed into the list that
  // replaces it would contain itself (an anchor to its own list, which no reader can load)
  YAML::Node controllers(YAML::NodeType::Sequence);
  if (root["controller"] && root["controller"].IsSequence()) {
    controllers = YAML::Clone(root["controller"]);
  } else if (root["controller"]) {
    controllers.push_back(YAML::Clone(root["controller"]));
  }
  controllers.push_back(feedback);
  root["controller"] = controllers;
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << root;
  return std::string(
             "# written by sepdyn analyze --design lqr: the scenario's controller plus an LQR\n"
             "# feedback designed on its linearisation about the equilibrium, starting there\n") +
         out.c_str() + "\n";
}

ScenarioFile load_scenario(const std::string& path, const std::vector<std::string>& overrides) {
  std::ifstream in(path);
  if (!in) throw InputError("scenario file '" + path + "': cannot be opened");
  std::stringstream text;
  text << in.rdbuf();
  return parse_scenario(text.str(), path, overrides);
}

}  // namespace sepdyn
