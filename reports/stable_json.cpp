#include "reports/stable_json.h"

#include "reports/json_text.h"

#include <charconv>
#include <cstdint>
#include <sstream>

namespace pushcert {

using nlohmann::ordered_json;

ordered_json exact_json(const Rational& q) { return to_string(q); }
ordered_json exact_json(const Vec2& p) { return ordered_json::array({to_string(p.x), to_string(p.y)}); }
ordered_json exact_json(const Vec3& v) {
  return ordered_json::array({to_string(v.x), to_string(v.y), to_string(v.z)});
}

namespace {

ordered_json cone_json(const CompositeFrictionCone& f) {
  ordered_json gens = ordered_json::array(), rays = ordered_json::array(),
               facets = ordered_json::array();
  for (const Vec3& g : f.generators) gens.push_back(exact_json(g));
  for (const Vec3& r : f.cone.rays()) rays.push_back(exact_json(r));
  for (const Vec3& h : f.cone.halfspaces()) facets.push_back(exact_json(h));
  return {{"generators", gens}, {"rays", rays}, {"halfspaces", facets}};
}

ordered_json region_json(const StableRegion& r) {
  ordered_json out;
  ordered_json hs = ordered_json::array(), sources = ordered_json::array();
  for (std::size_t i : r.irredundant) {
    hs.push_back(exact_json(primitive(r.constraints[i].normal)));
    sources.push_back(r.constraints[i].label());
  }
  out["halfspaces"] = hs;
  out["halfspace_sources"] = sources;
  ordered_json ext = ordered_json::array();
  for (const ExtremalDirection& d : r.extremal) {
    ordered_json e{{"v", exact_json(d.v)}, {"kind", to_string(d.kind)}};
    if (d.cor) e["cor"] = exact_json(*d.cor);
    ext.push_back(e);
  }
  out["extremal_directions"] = ext;
  out["pure_force"] = to_string(r.composite.pure_force);
  out["empty"] = r.empty();
  out["dimension"] = r.cone.dimension();
  out["outside_theorem4_strip"] = r.outside_theorem4_strip;
  out["endpoints"] = ordered_json::array({exact_json(r.contact.a), exact_json(r.contact.b)});
  out["normal"] = exact_json(r.contact.normal);
  ordered_json bands = ordered_json::array();
  for (const StableBand& b : r.bands)
    bands.push_back({{"source", to_string(b.source)},
                     {"normal", exact_json(b.normal)},
                     {"low", exact_json(b.low)},
                     {"high", exact_json(b.high)},
                     {"ccw_side", b.ccw_on_high_side ? "high" : "low"}});
  out["bands"] = bands;
  out["composite_friction_cone"] = cone_json(r.composite);
  return out;
}

}  // namespace

ordered_json stable_json(const Case& c, const std::vector<ContactStable>& results) {
  ordered_json doc;
  doc["case"] = c.name;
  doc["center_of_friction"] = exact_json(c.slider.cof_case());
  doc["mu"] = exact_json(c.mu);
  if (c.slider.circle())
    doc["circle"] = {{"center", exact_json(c.slider.circle()->center)}, {"radius", exact_json(c.slider.circle()->radius)}};
  else
    doc["r2"] = exact_json(c.slider.r2());
  ordered_json contacts = ordered_json::array();
  for (std::size_t i = 0; i < c.contacts.size(); ++i) {
    const ContactSpec& spec = c.contacts[i];
    ordered_json entry{{"id", spec.id}};
    if (spec.type == ContactSpec::Type::kLine) {
      entry["type"] = "line";
      const ordered_json region = region_json(*results[i].region);
      for (const auto& item : region.items()) entry[item.key()] = item.value();
    } else {
      entry["type"] = spec.type == ContactSpec::Type::kPoint       ? "point"
                      : spec.type == ContactSpec::Type::kPointEdge ? "point_edge"
                                                                   : "boundary";
      if (spec.type == ContactSpec::Type::kPoint) {
        entry["at"] = exact_json(spec.point.at);
        entry["normal"] = exact_json(spec.point.normal);
      }
      if (spec.type == ContactSpec::Type::kPointEdge) entry["edge"] = spec.edge;
      entry["stable"] = "not applicable: Stable is defined for line contacts";
      entry["pure_force"] = to_string(results[i].pure_force);
      if (results[i].composite) entry["composite_friction_cone"] = cone_json(*results[i].composite);
    }
    contacts.push_back(entry);
  }
  doc["contacts"] = contacts;
  return doc;
}

namespace {

bool is_scalar_array(const ordered_json& j) {
  if (!j.is_array()) return false;
  for (const auto& e : j)
    if (e.is_structured()) return false;
  return true;
}

// A scalar as dump() writes it, without building a string for each.
void append_scalar(const ordered_json& j, std::string* out) {
  if (j.is_string()) {
    append_json_string(j.get_ref<const std::string&>(), out);
  } else if (j.is_boolean()) {
    *out += j.get<bool>() ? "true" : "false";
  } else if (j.is_number_integer()) {
    char digits[24];
    const auto r = j.is_number_unsigned() ? std::to_chars(digits, digits + sizeof digits, j.get<std::uint64_t>())
                                          : std::to_chars(digits, digits + sizeof digits, j.get<std::int64_t>());
    out->append(digits, r.ptr);
  } else {
    *out += j.dump();  // null, floating point (dump's shortest form), empty containers
  }
}

void format_into(const ordered_json& j, int indent, std::string* out) {
  const std::size_t pad = static_cast<std::size_t>(indent) + 2;
  if (j.is_object() && !j.empty()) {
    *out += "{\n";
    std::size_t k = 0;
    for (const auto& item : j.items()) {
      out->append(pad, ' ');
      append_json_string(item.key(), out);
      *out += ": ";
      format_into(item.value(), indent + 2, out);
      *out += ++k < j.size() ? ",\n" : "\n";
    }
    out->append(static_cast<std::size_t>(indent), ' ');
    *out += '}';
  } else if (j.is_array() && !j.empty() && !is_scalar_array(j)) {
    *out += "[\n";
    for (std::size_t k = 0; k < j.size(); ++k) {
      out->append(pad, ' ');
      format_into(j[k], indent + 2, out);
      *out += k + 1 < j.size() ? ",\n" : "\n";
    }
    out->append(static_cast<std::size_t>(indent), ' ');
    *out += ']';
  } else if (j.is_array()) {
    *out += '[';
    for (std::size_t k = 0; k < j.size(); ++k) {
      if (k) *out += ", ";
      append_scalar(j[k], out);
    }
    *out += ']';
  } else {
    append_scalar(j, out);
  }
}

}  // namespace

std::string format_json(const ordered_json& doc) {
  std::string out;
  format_into(doc, 0, &out);
  return out;
}

namespace {

std::string show(const Vec2& p) { return "(" + to_string(p.x) + ", " + to_string(p.y) + ")"; }
std::string show(const Vec3& v) {
  return "(" + to_string(v.x) + ", " + to_string(v.y) + ", " + to_string(v.z) + ")";
}

}  // namespace

std::string stable_summary(const Case& c, const std::vector<ContactStable>& results) {
  std::ostringstream s;
  s << "case " << c.name << ": COF " << show(c.slider.cof_case()) << " (case frame), mu " << to_string(c.mu);
  if (c.slider.circle())
    s << ", disk of radius " << to_string(c.slider.circle()->radius) << " centered at "
      << show(c.slider.circle()->center) << " (slider frame)\n";
  else
    s << ", r^2 " << to_string(c.slider.r2()) << "\n";
  for (std::size_t i = 0; i < c.contacts.size(); ++i) {
    const ContactSpec& spec = c.contacts[i];
    const ContactStable& r = results[i];
    s << "  contact " << spec.id << " ("
      << (spec.type == ContactSpec::Type::kLine        ? "line"
          : spec.type == ContactSpec::Type::kPoint     ? "point"
          : spec.type == ContactSpec::Type::kPointEdge ? "point pusher on an edge"
                                                       : "point pusher on the boundary")
      << "): pure force " << to_string(r.pure_force) << " in F";
    if (!r.region) {
      s << "; Stable applies to line contacts only\n";
      continue;
    }
    const StableRegion& g = *r.region;
    s << ", from " << show(g.contact.a) << " to " << show(g.contact.b) << " (slider frame)\n";
    if (g.empty()) {
      s << "    Stable: no stable pushing direction\n";
      continue;
    }
    s << "    Stable: " << g.extremal.size() << " extremal direction"
      << (g.extremal.size() == 1 ? "" : "s") << ", cone of dimension " << g.cone.dimension() << "\n";
    for (const ExtremalDirection& d : g.extremal) {
      s << "      " << to_string(d.kind);
      if (d.cor)
        s << " about " << show(*d.cor);
      else
        s << " along " << show(Vec2{d.v.x, d.v.y});
      s << "   v = " << show(d.v) << "\n";
    }
  }
  return s.str();
}

}  // namespace pushcert
