#include "reports/scene_reader.h"

#include <cmath>
#include <filesystem>
#include <optional>
#include <set>

#include "geometry/polygon.h"
#include "reports/json_document.h"
#include "reports/output_files.h"
#include "reports/rational_literal.h"

namespace pushcert {

namespace {

using Type = JsonNode::Type;

std::string child(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }
std::string index(const std::string& path, std::size_t i) { return path + "[" + std::to_string(i) + "]"; }

void expect(const JsonNode& n, Type t, const std::string& path) {
  if (n.type != t) throw SceneError(path, std::string("expected ") + describe(t) + ", got " + describe(n.type));
}

void only_keys(const JsonNode& obj, const std::string& path, const std::set<std::string>& allowed) {
  for (const auto& m : obj.members)
    if (!allowed.count(m.first)) throw SceneError(child(path, m.first), "unknown field");
}

const JsonNode& required(const JsonNode& obj, const std::string& key, const std::string& path) {
  const JsonNode* n = obj.find(key);
  if (!n) throw SceneError(child(path, key), "required field is missing");
  return *n;
}

Rational number(const JsonNode& n, const std::string& path) {
  if (n.type != Type::kNumber && n.type != Type::kString)
    throw SceneError(path, std::string("expected a number (or a number in a string), got ") + describe(n.type));
  std::string why;
  const std::optional<Rational> q = parse_rational_literal(n.text, &why);
  if (!q) throw SceneError(path, why);
  return *q;
}

Rational positive(const JsonNode& n, const std::string& path) {
  const Rational q = number(n, path);
  if (sign(q) <= 0) throw SceneError(path, "must be positive (got " + to_string(q) + ")");
  return q;
}

long integer(const JsonNode& n, const std::string& path, long lo, long hi) {
  const Rational q = number(n, path);
  if (q.denominator() != 1) throw SceneError(path, "must be an integer (got " + to_string(q) + ")");
  if (q < lo || q > hi)
    throw SceneError(path, "must lie in [" + std::to_string(lo) + ", " + std::to_string(hi) + "] (got " + to_string(q) + ")");
  return static_cast<long>(to_double(q));
}

std::string text(const JsonNode& n, const std::string& path) {
  expect(n, Type::kString, path);
  return n.text;
}

Vec2 point(const JsonNode& n, const std::string& path) {
  expect(n, Type::kArray, path);
  if (n.items.size() != 2)
    throw SceneError(path, "expected a point [x, y], got " + std::to_string(n.items.size()) + " numbers");
  return {number(n.items[0], index(path, 0)), number(n.items[1], index(path, 1))};
}

std::vector<Vec2> polygon(const JsonNode& n, const std::string& path) {
  expect(n, Type::kArray, path);
  std::vector<Vec2> pts;
  for (std::size_t i = 0; i < n.items.size(); ++i) pts.push_back(point(n.items[i], index(path, i)));
  const PolygonCheck check = check_simple_polygon(pts);
  if (check.defect == PolygonDefect::kTooFewVertices)
    throw SceneError(path, "a polygon needs at least 3 vertices (got " + std::to_string(pts.size()) + ")");
  if (check.defect != PolygonDefect::kNone) throw SceneError(path, check.describe());
  return pts;
}

Pose pose(const JsonNode& n, const std::string& path) {
  expect(n, Type::kArray, path);
  if (n.items.size() != 3)
    throw SceneError(path, "expected a pose [x, y, theta_deg], got " + std::to_string(n.items.size()) + " numbers");
  return {to_double(number(n.items[0], index(path, 0))), to_double(number(n.items[1], index(path, 1))),
          to_double(number(n.items[2], index(path, 2))) * M_PI / 180};
}

}  // namespace

Scene read_scene(const std::string& json_text, const std::string& base_dir) {
  JsonNode root;
  try {
    root = parse_json_document(json_text);
  } catch (const JsonSyntaxError& e) {
    throw SceneError("", std::string("malformed JSON: ") + e.what());
  }
  expect(root, Type::kObject, "(document)");
  only_keys(root, "", {"name", "comment", "case", "workspace", "obstacles", "start", "goal", "goal_tolerance",
                       "pusher", "cost", "search", "collision"});
  const std::string name = text(required(root, "name", ""), "name");
  if (name.empty()) throw SceneError("name", "the name must not be empty");
  if (const JsonNode* c = root.find("comment")) text(*c, "comment");
  const std::string case_path = text(required(root, "case", ""), "case");
  std::filesystem::path cp(case_path);
  if (cp.is_relative() && !base_dir.empty()) cp = std::filesystem::path(base_dir) / cp;
  std::optional<Case> loaded;
  try {
    loaded = read_case_file(cp.string());
  } catch (const CaseError& e) {
    throw SceneError("case", cp.string() + ": " + e.what());
  }
  Scene sc(std::move(*loaded));
  sc.name = name;
  sc.case_path = case_path;
  const Case& cs = sc.slider_case;
  if (cs.slider.circle()) throw SceneError("case", "the planner needs a polygonal slider (line contacts), not a disk");

  const JsonNode& ws = required(root, "workspace", "");
  expect(ws, Type::kObject, "workspace");
  only_keys(ws, "workspace", {"min", "max"});
  sc.workspace_min = point(required(ws, "min", "workspace"), "workspace.min");
  sc.workspace_max = point(required(ws, "max", "workspace"), "workspace.max");
  if (!(sc.workspace_min.x < sc.workspace_max.x) || !(sc.workspace_min.y < sc.workspace_max.y))
    throw SceneError("workspace", "min must be below max in both coordinates");
  // Keeps the floating-point error of vertex positions far below kPoseSlack (1e-9).
  for (const Rational& v : {sc.workspace_min.x, sc.workspace_min.y, sc.workspace_max.x, sc.workspace_max.y})
    if (v < Rational(-10000) || v > Rational(10000))
      throw SceneError("workspace", "coordinates must lie within [-10000, 10000]");

  if (const JsonNode* obs = root.find("obstacles")) {
    expect(*obs, Type::kArray, "obstacles");
    if (obs->items.size() > kMaxSceneObstacles)
      throw SceneError("obstacles", "more than " + std::to_string(kMaxSceneObstacles) + " obstacles (got " +
                                        std::to_string(obs->items.size()) + "): beyond the scene format's limit");
    std::size_t vertices = 0;
    for (std::size_t i = 0; i < obs->items.size(); ++i) {
      if (obs->items[i].type == Type::kArray) vertices += obs->items[i].items.size();
      if (vertices > kMaxSceneObstacleVertices)
        throw SceneError(index("obstacles", i), "the obstacles have more than " +
                                                     std::to_string(kMaxSceneObstacleVertices) +
                                                     " vertices in all: beyond the scene format's limit");
    }
    for (std::size_t i = 0; i < obs->items.size(); ++i) {
      sc.obstacles.push_back(polygon(obs->items[i], index("obstacles", i)));
      for (std::size_t k = 0; k < sc.obstacles.back().size(); ++k) {
        const Vec2& v = sc.obstacles.back()[k];
        if (v.x < Rational(-10000) || v.x > Rational(10000) || v.y < Rational(-10000) || v.y > Rational(10000))
          throw SceneError(index(index("obstacles", i), k), "coordinates must lie within [-10000, 10000]");
      }
    }
  }
  sc.start = pose(required(root, "start", ""), "start");
  sc.goal = pose(required(root, "goal", ""), "goal");

  const JsonNode& tol = required(root, "goal_tolerance", "");
  expect(tol, Type::kObject, "goal_tolerance");
  only_keys(tol, "goal_tolerance", {"position", "angle_deg"});
  sc.goal_position_tolerance = to_double(positive(required(tol, "position", "goal_tolerance"), "goal_tolerance.position"));
  const Rational ang = positive(required(tol, "angle_deg", "goal_tolerance"), "goal_tolerance.angle_deg");
  if (ang > 180) throw SceneError("goal_tolerance.angle_deg", "must be at most 180 degrees");
  sc.goal_angle_tolerance = to_double(ang) * M_PI / 180;

  const JsonNode& pu = required(root, "pusher", "");
  expect(pu, Type::kObject, "pusher");
  only_keys(pu, "pusher", {"kind", "contacts", "min_turning_radius", "axle", "heading", "polygon"});
  const std::string kind = text(required(pu, "kind", "pusher"), "pusher.kind");
  if (kind == "omni")
    sc.pusher.kind = PusherKind::kOmni;
  else if (kind == "car")
    sc.pusher.kind = PusherKind::kCar;
  else if (kind == "arm")
    sc.pusher.kind = PusherKind::kArm;
  else
    throw SceneError("pusher.kind", "expected \"omni\", \"car\" or \"arm\", got \"" + kind + "\"");
  const JsonNode& ids = required(pu, "contacts", "pusher");
  expect(ids, Type::kArray, "pusher.contacts");
  if (ids.items.empty()) throw SceneError("pusher.contacts", "needs at least one contact id");
  for (std::size_t i = 0; i < ids.items.size(); ++i) {
    const std::string path = index("pusher.contacts", i);
    const std::string id = text(ids.items[i], path);
    std::size_t k = 0;
    while (k < cs.contacts.size() && cs.contacts[k].id != id) ++k;
    if (k == cs.contacts.size()) throw SceneError(path, "the case has no contact \"" + id + "\"");
    if (cs.contacts[k].type != ContactSpec::Type::kLine)
      throw SceneError(path, "contact \"" + id + "\" is not a line contact (the planner pushes with line contacts)");
    for (std::size_t j : sc.pusher.contacts)
      if (j == k) throw SceneError(path, "contact \"" + id + "\" is listed twice");
    sc.pusher.contacts.push_back(k);
  }
  if (sc.pusher.kind != PusherKind::kArm && sc.pusher.contacts.size() != 1)
    throw SceneError("pusher.contacts", std::string("a mobile robot (") + kind +
                                            ") pushes one edge; changing edges needs the \"arm\" pusher");
  const JsonNode* rmin = pu.find("min_turning_radius");
  const JsonNode* axle = pu.find("axle");
  const JsonNode* heading = pu.find("heading");
  if (sc.pusher.kind == PusherKind::kCar) {
    if (!rmin) throw SceneError("pusher.min_turning_radius", "required field is missing (the car's minimum turning radius)");
    sc.pusher.min_turning_radius = positive(*rmin, "pusher.min_turning_radius");
    const LineContact& lc = cs.contacts[sc.pusher.contacts[0]].line;
    sc.pusher.axle = axle ? cs.slider.to_slider_frame(point(*axle, "pusher.axle")) : Rational(1, 2) * (lc.a + lc.b);
    sc.pusher.heading = heading ? point(*heading, "pusher.heading") : lc.normal;
    if (sign(sc.pusher.heading.x) == 0 && sign(sc.pusher.heading.y) == 0)
      throw SceneError("pusher.heading", "the heading must be a nonzero direction");
    if (!(dot(sc.pusher.heading, lc.normal) > 0))
      throw SceneError("pusher.heading", "the car must drive into the slider (positive component along the contact's inward normal)");
  } else {
    if (rmin) throw SceneError("pusher.min_turning_radius", "only the \"car\" pusher has a turning radius");
    if (axle) throw SceneError("pusher.axle", "only the \"car\" pusher has an axle");
    if (heading) throw SceneError("pusher.heading", "only the \"car\" pusher has a heading");
  }
  if (const JsonNode* poly = pu.find("polygon")) {
    if (poly->type == Type::kArray && poly->items.size() > kMaxScenePusherVertices)
      throw SceneError("pusher.polygon", "more than " + std::to_string(kMaxScenePusherVertices) + " vertices (got " +
                                             std::to_string(poly->items.size()) + "): beyond the scene format's limit");
    if (sc.pusher.kind == PusherKind::kArm)
      throw SceneError("pusher.polygon", "the arm's extent is negligible (Section 4.4); give a polygon for omni or car only");
    for (const Vec2& p : polygon(*poly, "pusher.polygon")) sc.pusher.polygon.push_back(cs.slider.to_slider_frame(p));
  }

  const JsonNode& co = required(root, "cost", "");
  expect(co, Type::kObject, "cost");
  only_keys(co, "cost", {"a", "b", "c"});
  constexpr long kMaxWeight = 1000000;
  sc.cost.a = integer(required(co, "a", "cost"), "cost.a", 0, kMaxWeight);
  sc.cost.b = integer(required(co, "b", "cost"), "cost.b", 0, kMaxWeight);
  const JsonNode& c = required(co, "c", "cost");
  if (c.type != Type::kNull) sc.cost.c = integer(c, "cost.c", 0, kMaxWeight);

  const JsonNode& se = required(root, "search", "");
  expect(se, Type::kObject, "search");
  only_keys(se, "search", {"step", "grid", "max_configurations", "max_cost", "near_goal"});
  sc.search.step = to_double(positive(required(se, "step", "search"), "search.step"));
  const JsonNode& grid = required(se, "grid", "search");
  expect(grid, Type::kArray, "search.grid");
  if (grid.items.size() != 3) throw SceneError("search.grid", "expected [dx, dy, dtheta_deg]");
  for (std::size_t i = 0; i < 3; ++i) sc.search.grid[i] = to_double(positive(grid.items[i], index("search.grid", i)));
  const double cells = (to_double(sc.workspace_max.x - sc.workspace_min.x) / sc.search.grid[0] + 1) *
                       (to_double(sc.workspace_max.y - sc.workspace_min.y) / sc.search.grid[1] + 1) *
                       (360 / sc.search.grid[2] + 1) * static_cast<double>(sc.pusher.contacts.size());
  if (cells > 1e8)
    throw SceneError("search.grid", "the grid has too many cells (" + std::to_string(static_cast<long>(cells)) +
                                        " > 100000000 over all contacts); use larger cells");
  sc.search.max_configurations = integer(required(se, "max_configurations", "search"), "search.max_configurations", 1, 100000000);
  sc.search.max_cost = integer(required(se, "max_cost", "search"), "search.max_cost", 1, 10000000);
  if (const JsonNode* near = se.find("near_goal")) {
    expect(*near, Type::kObject, "search.near_goal");
    only_keys(*near, "search.near_goal", {"radius", "divisor"});
    sc.search.near_goal_radius = to_double(positive(required(*near, "radius", "search.near_goal"), "search.near_goal.radius"));
    sc.search.near_goal_divisor = static_cast<int>(integer(required(*near, "divisor", "search.near_goal"), "search.near_goal.divisor", 1, 64));
    if (cells * std::pow(sc.search.near_goal_divisor, 3) > 1e12)
      throw SceneError("search.near_goal.divisor", "the fine grid near the goal has too many cells; use a smaller divisor");
  }

  const std::string mode = text(required(root, "collision", ""), "collision");
  if (mode == "disk")
    sc.collision = CollisionMode::kDisk;
  else if (mode == "exact")
    sc.collision = CollisionMode::kExact;
  else
    throw SceneError("collision", "expected \"exact\" or \"disk\", got \"" + mode + "\"");
  return sc;
}

Scene read_scene_file(const std::string& file_path) {
  std::string text;
  switch (read_file_whole(file_path, &text, kMaxSceneFileBytes)) {
    case ReadFailure::kCannotOpen:
      throw SceneError("", "cannot open the file");
    case ReadFailure::kCannotRead:
      throw SceneError("", "cannot read the file");
    case ReadFailure::kTooLarge:
      throw SceneError("", "the file is larger than " + std::to_string(kMaxSceneFileBytes >> 20) +
                               " MiB, the scene format's limit");
    case ReadFailure::kNone:
      break;
  }
  return read_scene(text, std::filesystem::path(file_path).parent_path().string());
}

}  // namespace pushcert
