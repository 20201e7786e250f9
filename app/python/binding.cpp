// _pushcert: the extension module under the Python package `pushcert` (docs/python.md).
// Each function reads its inputs as the command line does, calls the same library
// functions and returns the same JSON document (as text, which the package parses and
// turns into Fractions and numpy arrays): the package is a front end beside the command
// line, with no analysis of its own. Every call that can take long releases the GIL
// while it computes. Bad input throws CaseError (path and reason), which becomes
// pushcert.InputError; a result that the library's own checks reject becomes
// pushcert.InternalError.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "analysis/adversary/conservatism_map.h"
#include "analysis/adversary/probe.h"
#include "analysis/controllability/controllability.h"
#include "analysis/controllability/point_contact.h"
#include "analysis/controllability/steering.h"
#include "analysis/design/fixture_design.h"
#include "analysis/physics/feet.h"
#include "analysis/physics/push_simulation.h"
#include "analysis/planning/refine.h"
#include "analysis/planning/search.h"
#include "analysis/planning/verify.h"
#include "analysis/stable_analysis.h"
#include "app/check/checker.h"
#include "geometry/velocity.h"
#include "reports/case_reader.h"
#include "reports/certify_document.h"
#include "reports/design_json.h"
#include "reports/feet_reader.h"
#include "reports/map_json.h"
#include "reports/plan_json.h"
#include "reports/rational_literal.h"
#include "reports/refutation_json.h"
#include "reports/scene_reader.h"
#include "reports/simulation_json.h"
#include "reports/stable_json.h"
#include "reports/steer_json.h"

namespace py = pybind11;

namespace pushcert {
namespace {

/// A result the library's own checks reject (the plan verifier): an internal error, as
/// the command line's exit code 1.
class InternalFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// An exact number given as text (the package turns int, Fraction and float into the
// case format's literals), read as the command line reads its flags.
Rational exact_of(const std::string& text, const std::string& path) {
  std::string why;
  const std::optional<Rational> q = parse_rational_literal(text, &why);
  if (!q) throw CaseError(path, why);
  return *q;
}

// The index of the line contact `id`, as the adversary commands find it.
std::size_t line_contact_index(const Case& c, const std::string& id) {
  std::string known;
  for (std::size_t i = 0; i < c.contacts.size(); ++i) {
    if (c.contacts[i].id == id) {
      if (c.contacts[i].type != ContactSpec::Type::kLine)
        throw CaseError("contact", "contacts[" + std::to_string(i) + "] ('" + id +
                                       "') is not a line contact; the adversary probes line contacts");
      return i;
    }
    known += (known.empty() ? "" : ", ") + c.contacts[i].id;
  }
  throw CaseError("contact", "no contact with id '" + id + "' (the case has: " + known + ")");
}

const char* contact_type(ContactSpec::Type t) {
  switch (t) {
    case ContactSpec::Type::kLine: return "line";
    case ContactSpec::Type::kPoint: return "point";
    case ContactSpec::Type::kPointEdge: return "point_edge";
    case ContactSpec::Type::kBoundary: return "boundary";
  }
  return "line";
}

std::string stable_document(const Case& c) {
  py::gil_scoped_release release;
  return stable_json(c, analyze_stable(c)).dump();
}

// `pushcert certify`'s document for the sets asked for: none (the default sets), all
// subsets, or several sets by id (each chosen as --set chooses one). Returns the
// document and the notes the command line prints.
std::pair<std::string, std::vector<std::string>> certify_document_of(
    const Case& c, const std::optional<std::vector<std::vector<std::string>>>& sets, bool all) {
  py::gil_scoped_release release;
  CertifySets chosen;
  std::vector<std::string> notes;
  if (sets) {
    if (sets->empty()) throw CaseError("sets", "no contact set given");
    for (std::size_t k = 0; k < sets->size(); ++k) {
      CertifySetsRequest request;
      request.ids = (*sets)[k];
      request.ids_name = "sets[" + std::to_string(k) + "]";
      const CertifySets one = choose_certify_sets(c, request, &notes);
      chosen.line.insert(chosen.line.end(), one.line.begin(), one.line.end());
      chosen.point.insert(chosen.point.end(), one.point.begin(), one.point.end());
    }
  } else {
    CertifySetsRequest request;
    request.all = all;
    request.all_name = "sets";
    request.ids_hint = "sets=[[...]]";
    chosen = choose_certify_sets(c, request, &notes);
  }
  const std::vector<ContactStable> stable = analyze_stable(c);
  std::vector<SetVerdicts> verdicts;
  for (const std::vector<std::size_t>& set : chosen.line) verdicts.push_back(certify_set(c, stable, set));
  std::vector<PointSetVerdicts> point_verdicts;
  for (const std::vector<std::size_t>& set : chosen.point) point_verdicts.push_back(certify_point_set(c, set));
  return {certify_document(c, stable, verdicts, point_verdicts).dump(), notes};
}

// pushcert-check's verdict on a certificate against a case, both as texts: its exit
// code and the line it prints.
std::pair<int, std::string> check_texts(const std::string& cert_name, const std::string& cert_text,
                                        const std::string& case_name, const std::string& case_text) {
  py::gil_scoped_release release;
  std::string line;
  const int code = check::verdict_of_texts(cert_name, cert_text, case_name, case_text, &line);
  return {code, line};
}

std::string design_document(const Case& c, int bits, std::size_t cap) {
  if (bits < 1 || bits > 64) throw CaseError("bits", "an integer from 1 to 64");
  if (cap < 1 || cap > 999999) throw CaseError("cap", "an integer from 1 to 999999");
  py::gil_scoped_release release;
  FixtureDesign d;
  try {
    d = design_fixtures(c, cap, bits);
  } catch (const std::invalid_argument& e) {
    throw CaseError("contacts", e.what());
  }
  return design_json(c, d, bits).dump();
}

// A pose (x, y, theta in degrees) read as `pushcert steer` reads --from and --to.
Pose pose_of(const std::vector<std::string>& texts, const std::string& path) {
  if (texts.size() != 3) throw CaseError(path, "expected x, y, theta (theta in degrees)");
  double parts[3];
  for (std::size_t i = 0; i < 3; ++i) parts[i] = to_double(exact_of(texts[i], path + "[" + std::to_string(i) + "]"));
  return Pose{parts[0], parts[1], parts[2] * M_PI / 180};
}

std::string steer_document(const Case& c, const std::vector<std::string>& ids, const std::vector<std::string>& from_text,
                           const std::vector<std::string>& to_text) {
  const Pose from = pose_of(from_text, "start"), to = pose_of(to_text, "goal");
  py::gil_scoped_release release;
  std::vector<std::size_t> set;
  for (const std::string& id : ids) {
    auto it = std::find_if(c.contacts.begin(), c.contacts.end(), [&](const ContactSpec& s) { return s.id == id; });
    if (it == c.contacts.end() || it->type != ContactSpec::Type::kLine)
      throw CaseError("set", "no line contact with id \"" + id + "\"");
    const std::size_t k = static_cast<std::size_t>(it - c.contacts.begin());
    if (std::find(set.begin(), set.end(), k) == set.end()) set.push_back(k);
  }
  if (set.empty()) throw CaseError("set", "no contact ids given");
  const SetVerdicts v = certify_set(c, analyze_stable(c), set);
  if (!v.controllable)
    throw CaseError("set", "the set is not controllable (" + v.controllability.reason +
                               "): no push sequence reaches every goal (Prop. 2)");
  const SetDirection d[2] = {v.controllability.v1, v.controllability.v2};
  const std::vector<PushSegment> plan = steer(d[0].v, d[1].v, from, to);
  return steer_json(c, d, from, plan, pose_error(integrate(from, plan), to)).dump();
}

// The direction of a probe: "direction" (vx, vy, w), "cor" (x, y with sense "ccw" or
// "cw") or "translation" (dx, dy), read as `pushcert probe` reads its flags.
Vec3 probe_direction(const std::string& kind, const std::vector<std::string>& texts, const std::string& sense) {
  std::vector<Rational> q;
  const std::size_t count = kind == "direction" ? 3 : 2;
  if (texts.size() != count)
    throw CaseError(kind, "expected " + std::to_string(count) + " numbers, got " + std::to_string(texts.size()));
  for (std::size_t i = 0; i < count; ++i) q.push_back(exact_of(texts[i], kind + "[" + std::to_string(i) + "]"));
  if (kind == "direction") {
    const Vec3 d{q[0], q[1], q[2]};
    if (is_zero(d)) throw CaseError("direction", "the zero twist is not a direction");
    return d;
  }
  if (kind == "translation") {
    if (sign(q[0]) == 0 && sign(q[1]) == 0) throw CaseError("translation", "the zero vector is not a direction");
    return Vec3{q[0], q[1], Rational(0)};
  }
  if (sense != "ccw" && sense != "cw") throw CaseError("sense", "'" + sense + "' is not ccw or cw");
  return rotation_about(Vec2{q[0], q[1]}, Rational(sense == "ccw" ? 1 : -1));
}

// `pushcert probe --json`'s document (the refutation certificate, not yet checked: the
// package has pushcert-check establish a refutation before returning it).
std::string probe_document(const Case& c, const std::string& contact, const std::string& kind,
                           const std::vector<std::string>& texts, const std::string& sense, long samples,
                           long evaluations, long seed) {
  if (samples < 3 || samples > 10000000) throw CaseError("samples", "an integer in [3, 10000000]");
  if (evaluations < 0 || evaluations > 100000000) throw CaseError("evaluations", "an integer in [0, 100000000]");
  if (seed < 0 || seed > 4294967295L) throw CaseError("seed", "an integer in [0, 4294967295]");
  const Vec3 v = probe_direction(kind, texts, sense);
  py::gil_scoped_release release;
  const std::size_t index = line_contact_index(c, contact);
  const std::vector<ContactStable> stable = analyze_stable(c);
  const StableRegion& region = *stable[index].region;
  ProbeOptions options;
  options.samples = static_cast<std::size_t>(samples);
  options.global_evaluations = static_cast<int>(evaluations);
  options.seed = static_cast<unsigned>(seed);
  const ProbeResult r = probe(c.slider, region.composite, v, options);
  return refutation_document(c, contact, v, r, region.cone.contains(v), region.composite).dump();
}

// A matrix of the trajectory as a numpy array of the same shape.
py::array_t<double> array_of(const Eigen::MatrixXd& m) {
  py::array_t<double> out({static_cast<py::ssize_t>(m.rows()), static_cast<py::ssize_t>(m.cols())});
  auto a = out.mutable_unchecked<2>();
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) a(i, j) = m(i, j);
  return out;
}
py::array_t<double> array_of(const Eigen::VectorXd& v) {
  py::array_t<double> out(static_cast<py::ssize_t>(v.size()));
  auto a = out.mutable_unchecked<1>();
  for (Eigen::Index i = 0; i < v.size(); ++i) a(i) = v[i];
  return out;
}

// `pushcert simulate --json`'s document and the whole trajectory as numpy arrays. The
// feet as the command chooses them: "adversary" (the adversary's worst distribution),
// "random" (`count` feet from `seed`), "file" (`text` is a feet file) or "witness"
// (`text` is a refutation certificate).
py::tuple simulate_document(const Case& c, const std::string& contact, const std::string& kind,
                            const std::vector<std::string>& texts, const std::string& sense, const std::string& feet_kind,
                            const std::string& text, long count, long seed, const std::string& mu_support,
                            const std::string& distance) {
  const Vec3 v = probe_direction(kind, texts, sense);
  const Rational mu_s = exact_of(mu_support, "mu_support");
  if (sign(mu_s) <= 0) throw CaseError("mu_support", to_string(mu_s) + " is not positive");
  if (seed < 0 || seed > 4294967295L) throw CaseError("seed", "an integer in [0, 4294967295]");
  PushSimulation r;
  SimulationRequest request{contact, v, mu_s, Rational(0), ""};
  {
    py::gil_scoped_release release;
    const std::size_t index = line_contact_index(c, contact);
    request.distance = distance.empty() ? default_push_distance(c.slider) : exact_of(distance, "distance");
    if (sign(request.distance) <= 0) throw CaseError("distance", to_string(request.distance) + " is not positive");
    std::vector<PointMass> feet;
    if (feet_kind == "random") {
      if (count < 1 || count > static_cast<long>(kMaxFeet))
        throw CaseError("feet", "random feet: a count in [1, " + std::to_string(kMaxFeet) + "]");
      try {
        feet = random_feet(c.slider, static_cast<std::size_t>(count), static_cast<std::uint64_t>(seed));
      } catch (const std::invalid_argument& e) {
        throw CaseError("feet", e.what());
      }
      request.feet_source = "random:" + std::to_string(count) + " seed " + std::to_string(seed);
    } else if (feet_kind == "file") {
      feet = read_feet(text, c);
      request.feet_source = "feet";
    } else if (feet_kind == "witness") {
      feet = read_witness_feet(text, c);
      request.feet_source = "witness";
    } else {
      const std::vector<ContactStable> stable = analyze_stable(c, {index});
      feet = probe(c.slider, stable[index].region->composite, v).witness;
      request.feet_source = "adversary";
    }
    try {
      r = simulate_push(c, index, v, feet, mu_s, request.distance);
    } catch (const std::invalid_argument& e) {
      throw CaseError("", e.what());
    }
  }
  const PushSimulationOptions options;
  const PushTrajectory& t = r.trajectory;
  py::dict arrays;
  arrays["time"] = array_of(t.time);
  arrays["slider_pose"] = array_of(Eigen::MatrixXd(t.slider_pose));
  arrays["pusher_pose"] = array_of(Eigen::MatrixXd(t.pusher_pose));
  arrays["distance"] = array_of(t.distance);
  arrays["slip"] = array_of(t.slip);
  arrays["rotation"] = array_of(t.rotation);
  arrays["separation"] = array_of(t.separation);
  arrays["foot_force"] = array_of(t.foot_force);
  arrays["foot_velocity"] = array_of(t.foot_velocity);
  arrays["foot_force_cap"] = array_of(t.foot_force_cap);
  arrays["contact_force"] = array_of(Eigen::MatrixXd(t.contact_force));
  return py::make_tuple(simulation_document(c, request, options, r).dump(), arrays);
}

// The map's cells as a grid (row 0 at the lowest y), one value per cell.
py::array_t<double> slack_grid(const ConservatismMap& map, const std::vector<MapCell>& cells) {
  py::array_t<double> out({map.grid, map.grid});
  auto a = out.mutable_unchecked<2>();
  for (int i = 0; i < map.grid; ++i)
    for (int j = 0; j < map.grid; ++j) a(i, j) = cells[static_cast<std::size_t>(i) * map.grid + j].slack;
  return out;
}

// `pushcert map`'s map.json document (its refutations of Stable's directions not yet
// checked: the package has pushcert-check establish each), and the LP slacks of the
// ccw and cw grids.
py::tuple map_document(const Case& c, const std::string& contact, int grid, long samples, int translations,
                       const std::optional<std::vector<std::string>>& window, int threads) {
  MapOptions options;
  if (grid < 1 || grid > 2000) throw CaseError("grid", "an integer in [1, 2000]");
  if (samples < 3 || samples > 1000000) throw CaseError("samples", "an integer in [3, 1000000]");
  if (translations < 0 || translations > 100000) throw CaseError("translations", "an integer in [0, 100000]");
  if (threads < 1 || threads > 64) throw CaseError("threads", "an integer in [1, 64]");
  options.grid = grid;
  options.samples = static_cast<std::size_t>(samples);
  options.translations = translations;
  options.threads = threads;
  if (window) {
    if (window->size() != 3) throw CaseError("window", "expected xmin, ymin, side");
    options.xmin = exact_of((*window)[0], "window[0]");
    options.ymin = exact_of((*window)[1], "window[1]");
    options.side = exact_of((*window)[2], "window[2]");
    if (sign(options.side) <= 0) throw CaseError("window", "the side must be positive");
  }
  ConservatismMap map;
  std::string doc;
  {
    py::gil_scoped_release release;
    const std::size_t index = line_contact_index(c, contact);
    const std::vector<ContactStable> stable = analyze_stable(c);
    const StableRegion& region = *stable[index].region;
    if (region.composite.cone.halfspaces().empty())
      throw CaseError("contact", "contact '" + contact + "' has no composite friction cone to map against");
    map = conservatism_map(c.slider, region, options);
    nlohmann::ordered_json findings = nlohmann::ordered_json::array();
    for (const StableRefutation& f : map.stable_refuted)
      findings.push_back(refutation_document(c, contact, primitive(f.v), f.result, true, region.composite));
    doc = map_json(c, contact, map, findings).dump();
  }
  return py::make_tuple(doc, slack_grid(map, map.ccw), slack_grid(map, map.cw));
}

// `pushcert plan --json`'s document for a scene file, or a scene's text whose case path
// is relative to base_dir.
std::string plan_document(const std::optional<std::string>& file, const std::string& text, const std::string& base_dir,
                          const std::string& search, bool exact_goal) {
  SearchOrder order;
  if (search == "astar")
    order = SearchOrder::kAStar;
  else if (search == "paper")
    order = SearchOrder::kPaper;
  else
    throw CaseError("search", "expected astar or paper, got '" + search + "'");
  py::gil_scoped_release release;
  std::unique_ptr<Planner> planner;
  try {
    planner = std::make_unique<Planner>(file ? read_scene_file(*file) : read_scene(text, base_dir));
  } catch (const std::invalid_argument& e) {
    throw CaseError("pusher", e.what());
  }
  const CheckedPlan checked = plan_and_verify(*planner, order, exact_goal);
  const PlanResult& result = checked.result;
  const std::optional<GoalRefinement>& refinement = checked.refinement;
  const std::optional<PlanVerdict>& verdict = checked.verdict;
  if (verdict && !verdict->ok) {
    std::string problems;
    for (const std::string& p : verdict->problems) problems += "\n  " + p;
    throw InternalFailure("the verifier rejects the plan:" + problems);
  }
  return plan_json(*planner, result, order, verdict ? &*verdict : nullptr, refinement ? &*refinement : nullptr).dump();
}

}  // namespace
}  // namespace pushcert

PYBIND11_MODULE(_pushcert, m) {
  using namespace pushcert;
  m.doc() = "The compiled core of the pushcert package: use the functions of `pushcert` (docs/python.md).";

  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const CaseError& e) {
      const py::object cls = py::module_::import("pushcert._errors").attr("InputError");
      const py::object error = cls(e.what(), e.path(), e.reason());
      PyErr_SetObject(cls.ptr(), error.ptr());
    } catch (const InternalFailure& e) {
      const py::object cls = py::module_::import("pushcert._errors").attr("InternalError");
      PyErr_SetObject(cls.ptr(), cls(e.what()).ptr());
    }
  });

  py::class_<Case>(m, "NativeCase", "A validated case (analysis/case.h), read by the case reader.")
      .def_property_readonly("name", [](const Case& c) { return c.name; })
      .def_property_readonly("comment", [](const Case& c) { return c.comment; })
      .def_property_readonly("mu", [](const Case& c) { return to_string(c.mu); })
      .def_property_readonly("fingerprint", [](const Case& c) { return c.fingerprint; })
      .def_property_readonly("contacts", [](const Case& c) {
        std::vector<std::pair<std::string, std::string>> out;
        for (const ContactSpec& s : c.contacts) out.emplace_back(s.id, contact_type(s.type));
        return out;
      });

  m.def("read_case_file", &read_case_file, py::arg("path"), py::call_guard<py::gil_scoped_release>(),
        "Reads and validates a case file (format v1).");
  m.def("read_case_text", &read_case, py::arg("text"), py::call_guard<py::gil_scoped_release>(),
        "Reads and validates the text of a case (format v1).");
  m.def("stable_document", &stable_document, py::arg("case"), "`pushcert stable --json` as JSON text.");
  m.def("certify_document", &certify_document_of, py::arg("case"), py::arg("sets"), py::arg("all"),
        "`pushcert certify --json` as JSON text, and the notes the command prints.");
  m.def("check_texts", &check_texts, py::arg("cert_name"), py::arg("cert_text"), py::arg("case_name"),
        py::arg("case_text"), "pushcert-check's exit code and line for a certificate and a case.");
  m.def("design_document", &design_document, py::arg("case"), py::arg("bits"), py::arg("cap"),
        "`pushcert design --json` as JSON text.");
  m.def("steer_document", &steer_document, py::arg("case"), py::arg("set"), py::arg("start"), py::arg("goal"),
        "`pushcert steer --json` as JSON text.");
  m.def("probe_document", &probe_document, py::arg("case"), py::arg("contact"), py::arg("kind"), py::arg("numbers"),
        py::arg("sense"), py::arg("samples"), py::arg("evaluations"), py::arg("seed"),
        "`pushcert probe --json` as JSON text (a refutation is not yet checked).");
  m.def("map_document", &map_document, py::arg("case"), py::arg("contact"), py::arg("grid"), py::arg("samples"),
        py::arg("translations"), py::arg("window"), py::arg("threads"),
        "`pushcert map`'s map.json as JSON text, and the ccw and cw LP slacks (row 0 at the lowest y).");
  m.def("simulate_document", &simulate_document, py::arg("case"), py::arg("contact"), py::arg("kind"),
        py::arg("numbers"), py::arg("sense"), py::arg("feet_kind"), py::arg("text"), py::arg("count"), py::arg("seed"),
        py::arg("mu_support"), py::arg("distance"),
        "`pushcert simulate --json` as JSON text, and the trajectory as numpy arrays.");
  m.def("plan_document", &plan_document, py::arg("file"), py::arg("text"), py::arg("base_dir"), py::arg("search"),
        py::arg("exact_goal"), "`pushcert plan --json` as JSON text.");
}
