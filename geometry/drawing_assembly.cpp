#include "geometry/drawing_assembly.h"

#include <gmp.h>

#include <algorithm>
#include <map>
#include <utility>

#include "geometry/hull_line_contacts.h"
#include "geometry/outward_flattening.h"
#include "geometry/polygon.h"
#include "geometry/polygons_meet.h"
#include "geometry/segment_distance.h"

namespace pushcert {

namespace {

// A loop as a polygon, with the piece each edge comes from (edge i: vertex i to i+1).
struct LoopPolygon {
  std::vector<Vec2> vertices;
  std::vector<std::size_t> edge_piece;
  std::vector<bool> straight;
  PolygonCheck check;
  BoundingBox box;
  std::size_t curves = 0;
};

LoopPolygon flatten_loop(const ChainedLoop& loop, const std::vector<BoundaryPiece>& pieces, bool material_on_left,
                         const Rational& chord_tolerance) {
  LoopPolygon poly;
  for (const ChainedLoop::Step& step : loop.steps) {
    const BoundaryPiece& given = pieces[step.piece];
    const BoundaryPiece piece = step.reversed ? reversed(given) : given;
    poly.vertices.push_back(piece.from);
    poly.edge_piece.push_back(step.piece);
    poly.straight.push_back(!piece.curved());
    if (!piece.curved()) continue;
    ++poly.curves;
    for (Vec2& v : outward_chain(piece, material_on_left, chord_tolerance)) {
      poly.vertices.push_back(std::move(v));
      poly.edge_piece.push_back(step.piece);
      poly.straight.push_back(false);
    }
  }
  poly.check = check_simple_polygon(poly.vertices);
  if (poly.vertices.size() >= 1) poly.box = bounding_box(poly.vertices);
  return poly;
}

bool box_inside(const BoundingBox& inner, const BoundingBox& outer) {
  return outer.xlo <= inner.xlo && inner.xhi <= outer.xhi && outer.ylo <= inner.ylo && inner.yhi <= outer.yhi;
}

void make_counterclockwise(LoopPolygon* p) {
  if (p->check.orientation > 0) return;
  const std::size_t n = p->vertices.size();
  std::reverse(p->vertices.begin(), p->vertices.end());
  // Edge k of the reversed list joins old vertices n-1-k and n-2-k: old edge n-2-k.
  std::vector<std::size_t> piece(n);
  std::vector<bool> straight(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t old = (2 * n - 2 - k) % n;
    piece[k] = p->edge_piece[old];
    straight[k] = p->straight[old];
  }
  p->edge_piece = std::move(piece);
  p->straight = std::move(straight);
  p->check.orientation = 1;
}

// Whether q is a perfect square of a rational; its root then.
std::optional<Rational> rational_sqrt(const Rational& q) {
  if (sign(q) < 0) return std::nullopt;
  mpz_srcptr num = mpq_numref(q.mpq()), den = mpq_denref(q.mpq());
  if (!mpz_perfect_square_p(num) || !mpz_perfect_square_p(den)) return std::nullopt;
  Rational r;
  mpz_sqrt(mpq_numref(r.mpq()), num);
  mpz_sqrt(mpq_denref(r.mpq()), den);
  mpq_canonicalize(r.mpq());
  return r;
}

bool on_hull_edge(const std::vector<Vec2>& hull, const Vec2& p, const Vec2& q) {
  for (std::size_t k = 0; k < hull.size(); ++k) {
    const Vec2& a = hull[k];
    const Vec2& b = hull[(k + 1) % hull.size()];
    if (on_segment(a, b, p) && on_segment(a, b, q)) return true;
  }
  return false;
}

}  // namespace

DrawingAssembly assemble_parts(const DrawingContents& contents, const AssemblyOptions& options) {
  DrawingAssembly out;
  const std::vector<BoundaryPiece>& pieces = contents.pieces;
  LoopChaining chained = chain_loops(pieces, options.tolerance);
  out.gaps = chained.gaps;
  for (const ChainProblem& p : chained.problems) out.problems.push_back({pieces[p.piece].source, p.reason});

  // Preliminary polygons (material taken on the left) give orientation and nesting.
  const std::size_t nl = chained.loops.size();
  std::vector<LoopPolygon> polys;
  std::vector<bool> bad(nl, false);
  for (std::size_t i = 0; i < nl; ++i) {
    const ChainedLoop& loop = chained.loops[i];
    try {
      polys.push_back(flatten_loop(loop, pieces, true, options.chord_tolerance));
    } catch (const std::invalid_argument& e) {
      polys.emplace_back();
      bad[i] = true;
      out.problems.push_back({pieces[loop.steps.front().piece].source, e.what()});
      continue;
    }
    const LoopPolygon& p = polys.back();
    if (p.check.defect != PolygonDefect::kNone) {
      bad[i] = true;
      std::string where = pieces[loop.steps.front().piece].source;
      if (p.check.defect == PolygonDefect::kSelfIntersecting && p.check.first >= 0 && p.check.second >= 0) {
        const std::string a = pieces[p.edge_piece[p.check.first]].source, b = pieces[p.edge_piece[p.check.second]].source;
        where = a;
        out.problems.push_back({where, "self-intersecting outline: " + (a == b ? a + " meets itself" : a + " meets " + b)});
      } else {
        out.problems.push_back({where, "not a simple outline of positive area: " + p.check.describe()});
      }
    }
  }
  // depth[i]: loops containing loop i; parent[i]: the innermost of them.
  constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  std::vector<std::size_t> depth(nl, 0), parent(nl, kNone);
  std::vector<std::vector<std::size_t>> inside(nl);
  for (std::size_t i = 0; i < nl; ++i)
    for (std::size_t j = 0; j < nl; ++j) {
      if (i == j || bad[i] || polys[j].vertices.empty() || !box_inside(polys[j].box, polys[i].box)) continue;
      if (locate_in_polygon(polys[i].vertices, polys[j].vertices.front()) == Location::kInside) {
        ++depth[j];
        inside[j].push_back(i);
      }
    }
  for (std::size_t j = 0; j < nl; ++j)
    for (std::size_t i : inside[j])
      if (parent[j] == kNone || depth[i] > depth[parent[j]]) parent[j] = i;

  // Final polygons, curves flattened away from the material.
  for (std::size_t i = 0; i < nl; ++i) {
    if (bad[i]) continue;
    const bool outer = depth[i] % 2 == 0;
    const bool material_on_left = outer == (polys[i].check.orientation > 0);
    if (!material_on_left && polys[i].curves > 0) {
      polys[i] = flatten_loop(chained.loops[i], pieces, false, options.chord_tolerance);
      if (polys[i].check.defect != PolygonDefect::kNone) {
        bad[i] = true;
        out.problems.push_back({pieces[chained.loops[i].steps.front().piece].source,
                                "self-intersecting outline after flattening its curves: " + polys[i].check.describe()});
        continue;
      }
    }
    make_counterclockwise(&polys[i]);
  }
  // Loops that meet are overlapping parts (or a hole touching its outline).
  for (std::size_t i = 0; i < nl; ++i)
    for (std::size_t j = i + 1; j < nl; ++j) {
      if (bad[i] || bad[j] || !boxes_meet(polys[i].box, polys[j].box)) continue;
      if (const auto hit = polygons_meet(polys[i].vertices, polys[j].vertices)) {
        const std::string a = pieces[polys[i].edge_piece[hit->first]].source;
        const std::string b = pieces[polys[j].edge_piece[hit->second]].source;
        out.problems.push_back({a, "overlapping outlines: " + a + " meets " + b});
        bad[i] = bad[j] = true;
      }
    }

  // Parts: outer loops with their holes.
  std::vector<std::size_t> part_of(nl, kNone);
  std::vector<DrawnPart> parts;
  std::vector<std::size_t> part_loop;
  for (std::size_t i = 0; i < nl; ++i) {
    if (depth[i] % 2 != 0) continue;
    DrawnPart part;
    const ChainedLoop& loop = chained.loops[i];
    part.source = pieces[loop.steps.front().piece].source;
    part_of[i] = parts.size();
    parts.push_back(std::move(part));
    part_loop.push_back(i);
  }
  std::vector<bool> part_bad(parts.size(), false);
  for (std::size_t i = 0; i < nl; ++i) {
    const std::size_t owner = depth[i] % 2 == 0 ? i : parent[i];
    if (owner == kNone || part_of[owner] == kNone) continue;
    const std::size_t k = part_of[owner];
    if (bad[i]) part_bad[k] = true;
    if (bad[i] || part_bad[k]) continue;
    DrawnPart& part = parts[k];
    part.curves += polys[i].curves;
    part.pieces += chained.loops[i].steps.size();
    if (owner != i) part.holes.push_back(polys[i].vertices);
  }
  for (std::size_t k = 0; k < parts.size(); ++k) {
    if (part_bad[k]) continue;
    const std::size_t i = part_loop[k];
    DrawnPart& part = parts[k];
    const LoopPolygon& poly = polys[i];
    part.outline = poly.vertices;
    const ChainedLoop& loop = chained.loops[i];
    for (const ChainedLoop::Step& s : loop.steps)
      if (s.piece < contents.piece_names.size() && !contents.piece_names[s.piece].empty()) {
        part.name = contents.piece_names[s.piece];
        break;
      }
    // A disk: one full circle of rational radius, no holes.
    if (loop.steps.size() == 1 && part.holes.empty()) {
      const BoundaryPiece& c = pieces[loop.steps.front().piece];
      if (c.kind == BoundaryPiece::Kind::kConicArc && c.closed() && sign(dot(c.u, c.v)) == 0 &&
          squared_length(c.u) == squared_length(c.v))
        if (const std::optional<Rational> r = rational_sqrt(squared_length(c.u))) part.disk = Circle{c.center, *r};
    }
    if (part.disk) {
      part.centroid = part.disk->center;
    } else {
      Rational area = twice_signed_area(part.outline);
      Vec2 moment = area * area_centroid(part.outline);
      for (const std::vector<Vec2>& h : part.holes) {
        const Rational ha = twice_signed_area(h);
        area -= ha;
        moment = moment - ha * area_centroid(h);
      }
      part.centroid = (Rational(1) / area) * moment;
      int id = 0;
      for (const HullLineContact& c : hull_line_contacts(part.outline, poly.straight, options.chord_tolerance))
        part.contacts.push_back(PartContact{"h" + std::to_string(++id), c.from, c.to, c.edge});
    }
  }

  // Which part (index), if any, has p strictly inside its footprint.
  auto part_containing = [&](const Vec2& p) -> std::size_t {
    for (std::size_t k = 0; k < parts.size(); ++k) {
      if (part_bad[k]) continue;
      const DrawnPart& part = parts[k];
      if (part.disk) {
        if (squared_length(p - part.disk->center) < part.disk->radius * part.disk->radius) return k;
        continue;
      }
      if (locate_in_polygon(part.outline, p) != Location::kInside) continue;
      bool in_hole = false;
      for (const std::vector<Vec2>& h : part.holes) in_hole = in_hole || locate_in_polygon(h, p) != Location::kOutside;
      if (!in_hole) return k;
    }
    return kNone;
  };

  // Contact-layer segments and their labels.
  std::vector<bool> label_used(contents.labels.size(), false);
  const Rational chord2 = options.chord_tolerance * options.chord_tolerance;
  // The text of the first unused label within the chord tolerance of the segment from a
  // to b (a point when a == b), which it then names; `fallback` when none is.
  auto take_label = [&](const Vec2& a, const Vec2& b, const std::string& fallback) {
    for (std::size_t l = 0; l < contents.labels.size(); ++l)
      if (!label_used[l] && squared_distance_to_segment(contents.labels[l].at, a, b) <= chord2) {
        label_used[l] = true;
        return contents.labels[l].text;
      }
    return fallback;
  };
  std::vector<std::vector<PartContact>> designed(parts.size());
  std::vector<std::vector<Vec2>> hulls(parts.size());
  for (std::size_t k = 0; k < parts.size(); ++k)
    if (!part_bad[k] && !parts[k].disk) hulls[k] = convex_hull(parts[k].outline);
  for (const DrawnContactSegment& seg : contents.contact_segments) {
    if (seg.from == seg.to) {
      out.problems.push_back({seg.source, "a contact segment of zero length"});
      continue;
    }
    std::size_t owner = kNone;
    for (std::size_t k = 0; k < parts.size() && owner == kNone; ++k)
      if (!part_bad[k] && !parts[k].disk && on_hull_edge(hulls[k], seg.from, seg.to)) owner = k;
    if (owner == kNone) {
      out.problems.push_back({seg.source, "the contact segment lies on no hull edge of a part"});
      continue;
    }
    designed[owner].push_back(PartContact{take_label(seg.from, seg.to, seg.default_id), seg.from, seg.to, std::nullopt});
  }
  for (std::size_t k = 0; k < parts.size(); ++k) {
    if (designed[k].empty()) continue;
    std::map<std::string, int> seen;
    for (const PartContact& c : designed[k])
      if (++seen[c.id] == 2) {
        out.problems.push_back({parts[k].source, "two contact segments of one part have the id '" + c.id + "'"});
        part_bad[k] = true;
      }
    parts[k].contacts = std::move(designed[k]);
    parts[k].designer_contacts = true;
  }
  // Point contacts: on an outline (a vertex or an edge), or a whole outline edge.
  for (const DrawnPointContact& pc : contents.point_contacts) {
    std::size_t owner = kNone, edge = kNone;
    for (std::size_t k = 0; k < parts.size() && owner == kNone; ++k) {
      if (part_bad[k] || parts[k].disk) continue;
      const std::vector<Vec2>& v = parts[k].outline;
      for (std::size_t i = 0; i < v.size() && owner == kNone; ++i) {
        const Vec2 &a = v[i], &b = v[(i + 1) % v.size()];
        if (pc.edge_to) {
          if ((pc.at == a && *pc.edge_to == b) || (pc.at == b && *pc.edge_to == a)) owner = k, edge = i;
        } else if (sign(cross(b - a, pc.at - a)) == 0 && sign(dot(pc.at - a, pc.at - b)) <= 0) {
          owner = k;
        }
      }
    }
    if (owner == kNone) {
      out.problems.push_back({pc.source, pc.edge_to ? "the point-contact segment is no edge of a part's outline"
                                                     : "the point contact lies on no part's outline"});
      continue;
    }
    PartPointContact c{take_label(pc.at, pc.edge_to ? *pc.edge_to : pc.at, pc.default_id), pc.at, std::nullopt,
                       std::nullopt};
    if (pc.edge_to) c.edge = edge;
    if (!pc.edge_to)
      for (const DrawnContactSegment& n : contents.point_normals)
        if (n.from == pc.at && n.from != n.to) c.normal = n.to - n.from;
    parts[owner].point_contacts.push_back(c);
  }
  for (const DrawnPoint& p : contents.cof_points) {
    const std::size_t k = part_containing(p.at);
    if (k == kNone) {
      out.problems.push_back({p.source, "the center-of-friction point lies inside no part"});
    } else if (parts[k].cof_mark) {
      out.problems.push_back({p.source, "a second center-of-friction point in the part of " + parts[k].source});
      part_bad[k] = true;
    } else {
      parts[k].cof_mark = p.at;
    }
  }
  for (std::size_t l = 0; l < contents.labels.size(); ++l) {
    if (label_used[l]) continue;
    const std::size_t k = part_containing(contents.labels[l].at);
    if (k != kNone && parts[k].name.empty()) parts[k].name = contents.labels[l].text;
  }
  for (std::size_t k = 0; k < parts.size(); ++k)
    if (!part_bad[k]) out.parts.push_back(std::move(parts[k]));
  // Deterministic order: by the smallest outline vertex (a disk: its leftmost point).
  auto key = [](const DrawnPart& p) {
    if (p.disk) return Vec2{p.disk->center.x - p.disk->radius, p.disk->center.y};
    return *std::min_element(p.outline.begin(), p.outline.end(),
                             [](const Vec2& a, const Vec2& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  };
  std::stable_sort(out.parts.begin(), out.parts.end(), [&](const DrawnPart& a, const DrawnPart& b) {
    const Vec2 ka = key(a), kb = key(b);
    return ka.x < kb.x || (ka.x == kb.x && ka.y < kb.y);
  });
  return out;
}

}  // namespace pushcert
