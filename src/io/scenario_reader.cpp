// Reading a scenario file into its spec (scenario_spec.hpp): the document's fields, their
// defaults and every rule that needs only the file. What needs the built model is checked by
// build_scenario (scenario_build.cpp).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "scenario_reading.hpp"

#include "sepdyn/common/error.hpp"
#include "sepdyn/io/scenario_spec.hpp"
#include "sepdyn/model/human.hpp"
#include "sepdyn/model/paper_biped.hpp"
#include "sepdyn/model/skateboard.hpp"
#include "sepdyn/model/springboard.hpp"

namespace sepdyn {
namespace {

using io::located;
using io::non_negative;
using io::positive;
using io::ReadContext;
using io::Reader;

// ---- model and base ----------------------------------------------------------------------------

// A drive's fields after its mode: the profile and, if dynamic, its inertia, damping, stiffness
// and servo (a prescribed one refuses those). A base coordinate's inertia is required (> 0: the
// base frame has no mass of its own); a joint coordinate's adds to its bodies' (>= 0).
BaseCoordinateSpec parse_drive(const Reader& r, ReadContext& ctx, BaseMode mode, bool of_base) {
  BaseCoordinateSpec c;
  c.mode = mode;
  c.profile =
      r.has("profile") ? io::read_profile(r.child("profile"), ctx) : MotionProfile::constant(0.0);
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

BaseCoordinateSpec parse_base_coordinate(const Reader& r, BaseAxis axis, ReadContext& ctx) {
  r.expect_keys({"mode", "profile", "inertia", "damping", "stiffness", "servo"});
  const std::string mode = r.choice("mode", {"prescribed", "dynamic"}, "prescribed");
  BaseCoordinateSpec c = parse_drive(
      r, ctx, mode == "dynamic" ? BaseMode::Dynamic : BaseMode::Prescribed, /*of_base=*/true);
  c.axis = axis;
  return c;
}

// A joint coordinate's drive, `drive: {xc: {mode, ...}}`: `prescribed` and `dynamic` as a base
// coordinate's; `free` (integrated from the initial state, as with no drive) takes nothing else.
std::optional<BaseCoordinateSpec> parse_coordinate_drive(const Reader& r, ReadContext& ctx) {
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

std::vector<BaseCoordinateSpec> read_base(const std::optional<Reader>& base, ReadContext& ctx) {
  std::vector<BaseCoordinateSpec> out;
  if (!base) return out;
  base->expect_keys({"x", "y", "tilt", "spin", "spin_radius", "extent"});
  const std::pair<const char*, BaseAxis> axes[] = {
      {"x", BaseAxis::X}, {"y", BaseAxis::Y}, {"tilt", BaseAxis::Tilt}, {"spin", BaseAxis::Spin}};
  for (const auto& [key, axis] : axes) {
    if (auto c = base->optional_child(key)) out.push_back(parse_base_coordinate(*c, axis, ctx));
  }
  return out;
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
                                       ReadContext& ctx,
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
    if (m.is_map("body_contacts")) {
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

// `springboard: {length, modulus, second_moment, mass | width, thickness, density,
// damping_ratio}` on a root joint with y alone: the tip of a cantilever (docs/diving.md), its y
// a dynamic drive with the first mode's stiffness, mass and damping, its angle turning with it
BaseCoordinateSpec read_springboard(const Reader& j,
                                    const std::string& x,
                                    const std::string& y,
                                    const std::string& angle,
                                    AngleOptions& turning) {
  if (y.empty() || !x.empty() || !angle.empty()) {
    j.fail("springboard", "given",
           "a springboard's tip moves along y alone: its joint names y and nothing else "
           "(coordinates: {y: ...})");
  }
  if (const auto d = j.optional_child("drive"); d && d->has(y))
    d->fail(y, "given", "the springboard drives it (give one of drive and springboard)");
  const Reader r = j.child("springboard");
  r.expect_keys({"length", "modulus", "second_moment", "mass", "width", "thickness", "density",
                 "damping_ratio", "start"});
  SpringboardSpec s;
  s.length = r.number("length", s.length);
  s.modulus = r.number("modulus");
  const auto optional = [&r](const char* key) {
    return r.has(key) ? std::optional<double>(r.number(key)) : std::nullopt;
  };
  s.second_moment = optional("second_moment");
  s.mass = optional("mass");
  s.width = optional("width");
  s.thickness = optional("thickness");
  s.density = optional("density");
  s.damping_ratio = r.number("damping_ratio", 0.0);
  const SpringboardEquivalent e =
      located(r, "length", [&] { return springboard_equivalent(s, r.path()); });
  turning.per_y = e.tip_slope;
  BaseCoordinateSpec drive;
  drive.mode = BaseMode::Dynamic;
  drive.inertia = e.mass;
  drive.stiffness = e.stiffness;
  drive.damping = e.damping;
  // the tip's start (m from the unloaded board, negative down): where it is pressed to
  drive.profile = MotionProfile::constant(r.number("start", 0.0));
  return drive;
}

// `floats: {sea | wave, length, beam, ...}` on a root joint: its y and angle float on the sea
// (docs/surf.md); the drives are added when the whole model is known (the water carries it all).
void read_float(const Reader& j, const std::string& y, const std::string& angle, ReadContext& ctx) {
  const Reader r = j.child("floats");
  if (y.empty() || angle.empty()) {
    j.fail("floats", "given",
           "a float heaves and pitches: its joint names both y and angle in `coordinates`");
  }
  if (const auto d = j.optional_child("drive"); d && (d->has(y) || d->has(angle))) {
    d->fail(d->has(y) ? y : angle, "given", "the float drives it (give one of drive and floats)");
  }
  if (ctx.floating) {
    j.fail("floats", "given", "one float per scenario: the first is at " + ctx.floating_where);
  }
  r.expect_keys({"sea", "wave", "length", "beam", "density", "added_mass", "added_inertia",
                 "damping_ratio", "heave_damping", "pitch_damping", "carries"});
  FloatSpec f;
  f.heave = y;
  f.pitch = angle;
  f.length = r.number("length", f.length);
  f.beam = r.number("beam", f.beam);
  f.density = r.number("density", f.density);
  const auto optional = [&r](const char* key) {
    return r.has(key) ? std::optional<double>(r.number(key)) : std::nullopt;
  };
  f.added_mass = optional("added_mass");
  f.added_inertia = optional("added_inertia");
  f.damping_ratio = r.number("damping_ratio", f.damping_ratio);
  f.heave_damping = optional("heave_damping");
  f.pitch_damping = optional("pitch_damping");
  f.carries = optional("carries");
  located(r, "length", [&] { check_float(f, r.path()); });
  if (r.has("sea") == r.has("wave")) {
    r.fail(r.has("sea") ? "wave" : "sea", r.has("sea") ? "given with sea" : "missing",
           "give the sea (sea: {hs, tp, ...}) or one regular wave (wave: {amplitude, frequency, "
           "phase})");
  }
  // the loads follow the sea over the board's length; the columns record it at the point
  const double length = f.length;
  if (r.has("sea")) {
    const Reader sea = r.child("sea");
    sea.expect_keys({"hs", "tp", "gamma", "components", "seed", "band"});
    const SeaState state = io::read_sea(sea, ctx);
    ctx.floating_sea = [state, length](double g) {
      const SeaUnderPlate plate = sea_under_plate(state, length, g);
      return std::array<MotionProfile, 4>{sea_elevation(state), sea_slope(state, g),
                                          plate.elevation, plate.slope};
    };
  } else {
    // A cos(w t + phase), as a wave of `type: rao` (docs/deck.md)
    const Reader wave = r.child("wave");
    wave.expect_keys({"amplitude", "frequency", "phase"});
    const double w = wave.number("frequency", std::nullopt, positive, "must be > 0 (rad/s)");
    const double amplitude =
        wave.number("amplitude", std::nullopt, non_negative, "must be >= 0 (m)");
    const double phase = wave.number("phase", 0.0);
    ctx.floating_sea = [=](double g) {
      const SeaUnderPlate plate = wave_under_plate(amplitude, w, phase, length, g);
      return std::array<MotionProfile, 4>{
          MotionProfile::sine(amplitude, w, phase + 0.5 * std::numbers::pi),
          wave_slope(amplitude, w, phase, g), plate.elevation, plate.slope};
    };
  }
  ctx.floating = std::move(f);
  ctx.floating_where = j.where("floats");
}

// A joint of a described tree: revolute to a parent, or a root joint to the base with all of
// (x, y, angle), a subset (`coordinates: {x: xc}`: the others fixed at `at` and `offset`), or
// none (`type: fixed`).
void parse_joint(ModelBuilder& b, const Reader& j, ReadContext& ctx) {
  j.expect_keys({"type", "parent", "child", "parent_point", "child_point", "coordinate",
                 "coordinates", "reference", "sense", "offset", "at", "drive", "floats",
                 "springboard"});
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
    if (j.is_map("coordinates")) {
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
  AngleOptions turning = angle;
  std::optional<BaseCoordinateSpec> spring;
  if (j.has("springboard")) spring = read_springboard(j, x, y, a, turning);
  b.add_planar(j.text("child"), x, y, a, child_point, turning, j.vector2("at", Vector2::Zero()));
  if (spring) b.drive_coordinate(y, *spring);
  std::vector<std::string> own;
  for (const std::string* name : {&x, &y, &a})
    if (!name->empty()) own.push_back(*name);
  add_drives(own);
  if (j.has("floats")) read_float(j, y, a, ctx);
}

// The bodies, joints, points and actuators of a described tree, added to `b`.
void parse_tree(ModelBuilder& b, const Reader& m, ReadContext& ctx) {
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
HumanParameters parse_human(const Reader& m, ReadContext& ctx, const std::string& prefix = "") {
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
                              ReadContext& ctx,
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

// The model's description (its base coordinates apart); `where` is the block that a build error
// is reported at (empty: none)
ModelBuilder read_model(const Reader& root,
                        ReadContext& ctx,
                        std::vector<std::string>& subsystems,
                        std::string& where) {
  const auto base = root.optional_child("base");
  if (root.has("subsystems")) {
    if (root.has("model")) root.fail("model", "given", "give `model` or `subsystems`, not both");
    where = root.where("subsystems");
    return parse_subsystems(root, base, ctx, subsystems);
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
    return b;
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
    return b;
  }
  if (m.has("builtin")) {
    m.expect_keys({"builtin", "parameters", "body_contacts"});
    return paper_biped_builder(parse_paper_biped(m, base, ctx));
  }
  m.expect_keys({"name", "base_name", "gravity", "bodies", "joints", "points", "actuators"});
  ModelBuilder b(m.text("name", "model"), m.text("base_name", "platform"));
  b.set_gravity(m.number("gravity", 9.81, non_negative, "must be >= 0 (m/s^2)"));
  if (base) b.set_spin_radius(base->number("spin_radius", 0.0));
  parse_tree(b, m, ctx);
  where = m.where();
  return b;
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

std::vector<ContactSpec> parse_contacts(const Reader& root, const ReadContext& ctx) {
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
ControllerSpec read_sensory(const Reader& r, ReadContext& ctx) {
  r.expect_keys({"type", "actuator", "body", "kp", "kd", "upright", "channels", "passive",
                 "deficit", "torque_feedback"});
  ControllerSpec c;
  c.type = ControllerSpec::Type::Sensory;
  c.where = r.where("type");
  SensorySpec& spec = c.sensory;
  spec.actuator = r.text("actuator");
  spec.body = r.text("body", "");
  spec.kp = r.number("kp", std::nullopt, non_negative, "must be >= 0 (N m/rad)");
  spec.kd = r.number("kd", 0.0, non_negative, "must be >= 0 (N m s/rad)");
  spec.upright = r.number("upright", 0.0);
  const Reader channels = r.child("channels");
  channels.expect_keys({"vestibular", "proprioceptive", "visual"});
  for (int k = 0; k < kChannels; ++k) {
    const char* name = to_string(Channel(k));
    const auto ch = channels.optional_child(name);
    if (!ch) continue;
    ch->expect_keys(k == static_cast<int>(Channel::Visual)
                        ? std::vector<std::string>{"weight", "delay", "noise", "scene"}
                        : std::vector<std::string>{"weight", "delay", "noise"});
    ChannelSpec& spec_c = spec.channels[static_cast<std::size_t>(k)];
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
    if (auto scene = ch->optional_child("scene")) spec.scene = io::read_profile(*scene, ctx);
  }
  if (auto passive = r.optional_child("passive")) {
    passive->expect_keys({"coordinate", "stiffness", "damping"});
    spec.passive_coordinate = passive->text("coordinate");
    spec.stiffness = passive->number("stiffness", 0.0, non_negative, "must be >= 0 (N m/rad)");
    spec.damping = passive->number("damping", 0.0, non_negative, "must be >= 0 (N m s/rad)");
  }
  if (auto tf = r.optional_child("torque_feedback")) {
    tf->expect_keys({"gain", "time_constant", "delay"});
    spec.torque_feedback.gain = tf->number("gain");
    spec.torque_feedback.time_constant =
        tf->number("time_constant", std::nullopt, positive, "must be > 0 (s)");
    spec.torque_feedback.delay = tf->number("delay", 0.0, non_negative, "must be >= 0 (s)");
  }
  if (r.has("deficit")) {
    const std::vector<std::string> deficits =
        r.is_list("deficit") ? r.texts("deficit") : std::vector<std::string>{r.text("deficit")};
    for (const std::string& d : deficits)
      located(r, "deficit", [&] { apply_deficit(d, spec, r.path() + ".deficit"); });
  }
  return c;
}

NamedField named(const Reader& r, const std::string& key, const std::string& name) {
  return {name, {r.where(key), r.path() + "." + key}};
}

// {name: value} by coordinate or actuator name, in file order
std::vector<NamedValue> named_values(const Reader& r) {
  std::vector<NamedValue> out;
  for (const auto& [key, value] : r.entries())
    out.push_back({named(r, key, key), value.as_number()});
  return out;
}

ControllerSpec read_one_controller(const Reader& r, ReadContext& ctx) {
  const std::string type =
      r.choice("type", {"none", "hip-pd", "coactivation", "linear", "ankle-pd", "sensory"});
  if (type == "sensory") return read_sensory(r, ctx);
  ControllerSpec c;
  if (type == "none") {
    r.expect_keys({"type"});
    return c;
  }
  if (type == "hip-pd") {
    r.expect_keys({"type", "kp", "kd", "subsystem"});
    c.type = ControllerSpec::Type::HipPd;
    c.kp = r.number("kp", 400.0);
    c.kd = r.number("kd", 40.0);
    if (r.has("subsystem")) c.subsystem = named(r, "subsystem", r.text("subsystem"));
    c.where = r.where(r.has("subsystem") ? "subsystem" : "type");
    return c;
  }
  if (type == "ankle-pd") {
    r.expect_keys({"type", "actuator", "coordinate", "kp", "kd", "upright", "reference"});
    // the paper biped's names are the defaults: its stance ankle on its stance leg
    const PaperBipedControlNames biped;
    c.type = ControllerSpec::Type::AnklePd;
    c.actuator = r.text("actuator", biped.stance_ankle);
    c.coordinate = r.text("coordinate", biped.stance_leg);
    c.kp = r.number("kp", std::nullopt, non_negative, "must be >= 0 (N m/rad)");
    c.kd = r.number("kd", 0.0, non_negative, "must be >= 0 (N m s/rad)");
    c.upright = r.number("upright", std::numbers::pi);
    c.gravito_inertial = r.choice("reference", {"gravito-inertial", "vertical"},
                                  "gravito-inertial") == "gravito-inertial";
    c.where = r.where("actuator");
    return c;
  }
  if (auto ref = r.optional_child("reference")) {
    // a number holds the coordinate; a profile (a map) moves the reference along it
    for (const auto& [key, value] : ref->entries()) {
      if (value.is_map()) {
        c.planned.emplace_back(named(*ref, key, key), read_profile(value, ctx));
      } else {
        c.reference.push_back({named(*ref, key, key), value.as_number()});
      }
    }
  }
  if (type == "coactivation") {
    // U = -K E'(Theta - Theta*) - L E' Thetad, E the actuator map on the listed coordinates
    r.expect_keys({"type", "actuators", "coordinates", "K", "L", "reference", "delay"});
    const PaperBipedControlNames biped;
    c.type = ControllerSpec::Type::Coactivation;
    c.actuators = r.has("actuators") ? r.texts("actuators") : biped.hip_actuators;
    c.coordinates = r.has("coordinates") ? r.texts("coordinates") : biped.link_angles;
    c.actuators_source = {r.where("actuators"), r.path() + ".actuators"};
    c.coordinates_source = {r.where("coordinates"), r.path() + ".coordinates"};
    c.K = r.numbers("K");
    c.L = r.numbers("L");
    if (c.K.size() != c.actuators.size())
      r.fail("K", std::to_string(c.K.size()) + " entries",
             "expected one per actuator (" + std::to_string(c.actuators.size()) + ")");
    if (c.L.size() != c.actuators.size())
      r.fail("L", std::to_string(c.L.size()) + " entries",
             "expected one per actuator (" + std::to_string(c.actuators.size()) + ")");
  } else {  // linear
    r.expect_keys({"type", "gains", "reference", "offset", "delay", "senses"});
    c.type = ControllerSpec::Type::Linear;
    for (const Reader& g : r.list("senses")) {
      g.expect_keys({"actuator", "signal", "gain", "reference", "time_constant"});
      SenseSpec sense;
      sense.actuator = named(g, "actuator", g.text("actuator"));
      sense.signal = named(g, "signal", g.text("signal"));
      sense.gain = g.number("gain");
      sense.reference = g.number("reference", 0.0);
      sense.time_constant =
          g.number("time_constant", 0.005, positive, "must be > 0 (s): a receptor's lag");
      sense.where = g.where("signal");
      sense.path = g.path();
      c.senses.push_back(sense);
    }
    for (const Reader& g : r.list("gains", true)) {
      g.expect_keys({"actuator", "coordinate", "kp", "kd"});
      GainSpec gain;
      gain.actuator = named(g, "actuator", g.text("actuator"));
      gain.coordinate = named(g, "coordinate", g.text("coordinate"));
      gain.kp = g.number("kp", 0.0);
      gain.kd = g.number("kd", 0.0);
      c.gains.push_back(gain);
    }
    if (auto off = r.optional_child("offset")) c.offset = named_values(*off);
  }
  c.delay = r.number("delay", 0.0, non_negative, "must be >= 0 (s)");
  c.where = r.where(r.has("delay") ? "delay" : "type");
  return c;
}

std::vector<ControllerSpec> read_controllers(const Reader& root, ReadContext& ctx) {
  std::vector<ControllerSpec> out;
  if (!root.has("controller")) return out;
  if (root.is_list("controller")) {
    for (const Reader& c : root.list("controller")) out.push_back(read_one_controller(c, ctx));
  } else {
    out.push_back(read_one_controller(root.child("controller"), ctx));
  }
  return out;
}

// ---- simulation -----------------------------------------------------------------------------
SimulationOptions parse_simulation(const Reader& root, SystemOptions& system) {
  SimulationOptions o;
  system.energy_accounting = true;
  system.friction_check = SystemOptions::FrictionCheck::Total;
  const auto s = root.optional_child("simulation");
  if (!s) return o;
  s->expect_keys({"start_time", "end_time", "output_interval", "integrator", "rtol", "atol",
                  "max_step", "step", "max_steps", "baumgarte", "erk_method", "jacobian",
                  "energy_accounting", "friction_check", "stop_when", "max_samples"});
  o.start_time = s->number("start_time", 0.0);
  o.max_samples = s->number(
      "max_samples", 1e6, [](double v) { return v >= 1.0 && v <= 1e12; },
      "must be in [1, 1e12] (samples a run may record; --allow-large lifts the limit)");
  o.end_time = s->number(
      "end_time", 10.0, [&](double v) { return v > o.start_time; }, "must be > start_time (s)");
  o.output_interval = s->number("output_interval", 0.01, positive, "must be > 0 (s)");
  o.integrator.kind =
      integrator_from_string(s->choice("integrator", integrator_names(), "cvode-bdf"), "");
  o.integrator.relative_tolerance = s->number("rtol", 1e-8, positive, "must be > 0");
  o.integrator.absolute_tolerance = s->number("atol", 1e-10, positive, "must be > 0");
  o.integrator.erk_method = erk_method_from_string(
      s->choice("erk_method", {"verner-6-5", "dormand-prince-5-4", "fehlberg-7-8"}, "verner-6-5"),
      "");
  o.integrator.jacobian = s->choice("jacobian", {"cvode", "unit-scaled"}, "unit-scaled") == "cvode"
                              ? BdfJacobian::Cvode
                              : BdfJacobian::UnitScaled;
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

// initial: body coordinates by name, the projection, and the past of delayed feedback
InitialSpec read_initial(const Reader& root, ReadContext& ctx) {
  InitialSpec out;
  const auto init = root.optional_child("initial");
  if (!init) return out;
  init->expect_keys({"q", "qd", "project", "tolerance", "history"});
  if (const auto q = init->optional_child("q")) out.q = named_values(*q);
  if (const auto qd = init->optional_child("qd")) out.qd = named_values(*qd);
  out.project = init->flag("project", false);
  out.tolerance = init->number("tolerance", 1e-9, positive, "must be > 0 (m, m/s)");
  if (const auto history = init->optional_child("history")) {
    out.history_source = {init->where("history"), init->path() + ".history"};
    for (const auto& [name, profile] : history->entries())
      out.history.emplace_back(named(*history, name, name), io::read_profile(profile, ctx));
  }
  return out;
}

OutputOptions read_outputs(const Reader& root) {
  OutputOptions out;
  if (auto o = root.optional_child("outputs")) {
    o->expect_keys({"csv", "summary", "report"});
    out.csv = o->flag("csv", true);
    out.summary = o->flag("summary", true);
    out.report = o->flag("report", true);
  }
  return out;
}

}  // namespace

void FieldSource::fail(const std::string& value, const std::string& rule) const {
  throw InputError(where + ": " + path + " = " + value + ": " + rule);
}

ScenarioSpec read_scenario_spec(const std::string& text,
                                const std::string& source,
                                const std::vector<std::string>& overrides) {
  return io::read_scenario_document(io::load_document(text, source), source, overrides);
}

namespace io {

ScenarioSpec read_scenario_document(DocPtr root_node,
                                    const std::string& source,
                                    const std::vector<std::string>& overrides) {
  if (root_node->kind != DocNode::Kind::Map)
    throw InputError(source + ": a scenario file is a YAML map (name:, model:, ...)");
  for (const auto& o : overrides) root_node = io::with_override(root_node, o);

  ScenarioSpec spec;
  spec.source = source;
  ReadContext ctx;
  ctx.directory = std::filesystem::path(source).parent_path().string();
  const Reader root(root_node.get(), "", source, &spec.resolved);
  // a study file reaching a command (or Python) that takes one scenario: say what it is, not
  // that `study` is an unknown key
  if (root.has("study") && root.has("scenarios")) {
    root.fail("study", root.text("study"),
              "a study file (several scenarios on one page): `sepdyn run` and "
              "`sepdyn check` take it; this command takes one scenario: give one of the files its "
              "`scenarios` list");
  }
  root.expect_keys({"name", "description", "model", "subsystems", "world", "base", "contacts",
                    "controller", "initial", "simulation", "outputs"});
  spec.name = root.text("name", std::filesystem::path(source).stem().string());
  spec.description = root.text("description", "");
  std::vector<std::string> subsystems;
  spec.model = read_model(root, ctx, subsystems, spec.model_where);
  spec.base = read_base(root.optional_child("base"), ctx);
  spec.contacts = parse_contacts(root, ctx);
  spec.simulation = parse_simulation(root, spec.system);
  spec.controllers = read_controllers(root, ctx);
  spec.initial = read_initial(root, ctx);
  spec.outputs = read_outputs(root);
  if (ctx.floating) {
    // the wave numbers need the model's gravity, known once the model is read
    const auto [elevation, slope, under_elevation, under_slope] =
        ctx.floating_sea(spec.model.gravity());
    ctx.floating->elevation = under_elevation;
    ctx.floating->slope = under_slope;
    spec.system.recorded.push_back({"wave.elevation", "m", elevation});
    spec.system.recorded.push_back({"wave.slope", "rad", slope});
    spec.floating = std::move(ctx.floating);
    spec.floating_where = ctx.floating_where;
  }
  spec.contacts_where = root.where("contacts");
  spec.initial_where = root.where("initial");
  spec.simulation_where = root.where("simulation");
  spec.disturbance_period = ctx.disturbance_period;
  spec.warnings = ctx.warnings;
  return spec;
}

}  // namespace io

ScenarioSpec load_scenario_spec(const std::string& path,
                                const std::vector<std::string>& overrides) {
  if (std::error_code ec; std::filesystem::is_directory(path, ec))
    throw InputError("scenario file '" + path + "': is a folder (expected a scenario's YAML file)");
  std::ifstream in(path);
  if (!in) throw InputError("scenario file '" + path + "': cannot be opened");
  std::stringstream text;
  text << in.rdbuf();
  return read_scenario_spec(text.str(), path, overrides);
}

}  // namespace sepdyn
