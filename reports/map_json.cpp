#include "reports/map_json.h"

#include "reports/stable_json.h"

namespace pushcert {

namespace {

nlohmann::ordered_json class_rows(const ConservatismMap& map, const std::vector<MapCell>& cells) {
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (int i = map.grid - 1; i >= 0; --i) {  // top row first, as drawn
    std::string row;
    for (int j = 0; j < map.grid; ++j) {
      const MapCell& c = cells[static_cast<std::size_t>(i) * map.grid + j];
      row += c.refuted ? (c.in_stable ? 'X' : 'R') : (c.in_stable ? 'S' : 'G');
    }
    rows.push_back(row);
  }
  return rows;
}

}  // namespace

nlohmann::ordered_json map_json(const Case& c, const std::string& contact, const ConservatismMap& map,
                                const nlohmann::ordered_json& stable_refutations) {
  nlohmann::ordered_json doc;
  doc["case"] = c.name;
  doc["contact"] = contact;
  doc["window"] = {exact_json(map.xmin), exact_json(map.ymin), exact_json(map.side)};
  doc["grid"] = map.grid;
  doc["samples"] = map.samples;
  doc["directions"] = map.directions;
  doc["in_stable"] = map.stable;
  doc["refuted"] = map.refuted;
  doc["not_refuted"] = map.guaranteed;
  doc["not_refuted_in_stable"] = map.guaranteed_in_stable;
  doc["share_found_by_stable"] = map.share_found_by_stable();
  doc["not_refuted_missed_outside_theorem4_strip"] = map.guaranteed_missed_outside_strip;
  doc["stable_directions_refuted"] = map.stable_refuted.size();
  doc["stable_refutations"] = stable_refutations;
  std::size_t tr_stable = 0, tr_refuted = 0;
  for (const MapCell& t : map.translations) {
    tr_stable += t.in_stable;
    tr_refuted += t.refuted;
  }
  doc["translations"] = {{"count", map.translations.size()}, {"in_stable", tr_stable}, {"refuted", tr_refuted}};
  doc["seconds"] = {{"lp", map.seconds_lp}, {"exact", map.seconds_exact}};
  doc["legend"] = "rows top (largest y) first; S in Stable, G not refuted but missed by Stable, R refuted, "
                  "X in Stable and refuted";
  doc["ccw_rows"] = class_rows(map, map.ccw);
  doc["cw_rows"] = class_rows(map, map.cw);
  return doc;
}

}  // namespace pushcert
