#include "analysis/controllability/verdict_pipeline.h"

#include <algorithm>
#include <map>
#include <set>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "geometry/cone_kernel.h"

namespace pushcert {

namespace {

// Stable's extreme rays of one contact in T, from exact inputs converted to T.
template <class T>
struct KernelInputs {
  std::vector<Vec2T<T>> support;
  T r2, mu;
  explicit KernelInputs(const Case& c) : r2(from_rational<T>(c.slider.r2())), mu(from_rational<T>(c.mu)) {
    for (const Vec2& x : c.slider.support().vertices) support.push_back(from_rational<T>(x));
  }
  StableInputT<T> input(const LineContact& l) const {
    StableInputT<T> in;
    in.support = &support;
    in.r2 = r2;
    in.a = from_rational<T>(l.a);
    in.b = from_rational<T>(l.b);
    in.normal = from_rational<T>(l.normal);
    in.mu = mu;
    return in;
  }
};

// A contact's extreme rays, and for the translations that an end point's band gives
// (tip line and bisector of a vertex p) the vertex and the sign: two contacts sharing
// a vertex can have the very same such ray, and a set keeps it once.
//
// Each ray lies exactly on the planes of its two tight constraints. An end point's
// tip line and bisector are the same planes for the two contacts sharing that vertex,
// so a set's rays can be exactly coplanar; the plane ids say so (span_facts).
template <class T>
struct ContactRays {
  std::vector<Vec3T<T>> rays;
  std::vector<const Vec2*> vertex;  ///< per ray: &contact.a or &contact.b, or null
  std::vector<bool> negated;
  std::vector<GeneratorPlanes> planes;
};

// Plane ids of the eight constraints of each line contact: an end point's tip line
// and bisector are keyed by the vertex (exact comparison), friction lines are the
// contact's own.
std::vector<std::array<int, 8>> constraint_planes(const Case& c) {
  std::vector<Vec2> vertices;
  auto vertex_id = [&](const Vec2& p) {
    for (std::size_t i = 0; i < vertices.size(); ++i)
      if (vertices[i] == p) return static_cast<int>(i);
    vertices.push_back(p);
    return static_cast<int>(vertices.size() - 1);
  };
  std::vector<std::array<int, 8>> ids(c.contacts.size());
  const int friction_base = 2 * static_cast<int>(2 * c.contacts.size());
  for (std::size_t i = 0; i < c.contacts.size(); ++i) {
    if (c.contacts[i].type != ContactSpec::Type::kLine) continue;
    const int a = vertex_id(c.contacts[i].line.a), b = vertex_id(c.contacts[i].line.b);
    for (int k = 0; k < 4; ++k) ids[i][k] = friction_base + 4 * static_cast<int>(i) + k;
    ids[i][4] = 2 * a;
    ids[i][5] = 2 * a + 1;
    ids[i][6] = 2 * b;
    ids[i][7] = 2 * b + 1;
  }
  return ids;
}

// With `support`, the kernel's friction bands take their extremes over those points
// instead of the whole support (they must hold the extreme points of both directions).
// With `bands`, those are the contact's bands (exactly what stable_bands would give).
template <class T>
bool contact_rays(const KernelInputs<T>& k, const LineContact& l, const std::array<int, 8>& plane_ids,
                  ContactRays<T>* out, const std::vector<Vec2T<T>>* support = nullptr,
                  const std::array<BandT<T>, 4>* bands = nullptr) {
  std::vector<RaySource> sources;
  StableInputT<T> in = k.input(l);
  if (support) in.support = support;
  if (!stable_cone_rays(stable_halfspace_normals(bands ? *bands : stable_bands(in)), &out->rays, &sources)) return false;
  for (const RaySource& s : sources) {
    // Constraints 4, 5 are end point a's band, 6, 7 end point b's (stable_bands).
    const bool band_pair = s.j == s.i + 1 && s.i % 2 == 0;
    out->vertex.push_back(band_pair && s.i == 4 ? &l.a : (band_pair && s.i == 6 ? &l.b : nullptr));
    out->negated.push_back(s.negated);
    out->planes.push_back({plane_ids[s.i], plane_ids[s.j]});
  }
  return true;
}

// The generators of a set: the rays of its contacts, shared end-point translations
// once. `index` gets (contact, ray) per generator.
template <class T>
void set_generators(const std::vector<std::size_t>& set, const std::vector<ContactRays<T>>& rays,
                    std::vector<Vec3T<T>>* g, std::vector<std::pair<std::size_t, std::size_t>>* index,
                    std::vector<GeneratorPlanes>* planes) {
  g->clear();
  index->clear();
  planes->clear();
  for (std::size_t i : set) {
    const ContactRays<T>& c = rays[i];
    for (std::size_t r = 0; r < c.rays.size(); ++r) {
      if (c.vertex[r]) {
        bool seen = false;
        for (const auto& [j, q] : *index)
          seen |= rays[j].vertex[q] && rays[j].negated[q] == c.negated[r] && *rays[j].vertex[q] == *c.vertex[r];
        if (seen) continue;
      }
      g->push_back(c.rays[r]);
      index->push_back({i, r});
      planes->push_back(c.planes[r]);
    }
  }
}

void check_sets(const Case& c, const std::vector<std::vector<std::size_t>>& sets) {
  if (c.slider.circle()) throw std::invalid_argument("pipeline_verdicts: a disk slider has no line contacts");
  for (const std::vector<std::size_t>& s : sets)
    for (std::size_t i : s) {
      if (i >= c.contacts.size())
        throw std::invalid_argument("pipeline_verdicts: contact index " + std::to_string(i) + " out of range");
      if (c.contacts[i].type != ContactSpec::Type::kLine)
        throw std::invalid_argument("pipeline_verdicts: contact '" + c.contacts[i].id + "' is not a line contact");
    }
}

std::vector<bool> used_contacts(const Case& c, const std::vector<std::vector<std::size_t>>& sets) {
  std::vector<bool> used(c.contacts.size(), false);
  for (const std::vector<std::size_t>& s : sets)
    for (std::size_t i : s) used[i] = true;
  return used;
}

SetProperties properties(const SpanFacts& f) { return {f.rotation_pair, f.spans_rotating_plane}; }

// Both verdicts only grow with the set: the positive span of a superset contains the
// subset's, so a set containing a controllable (STLC) set is controllable (STLC).
// Sets whose two verdicts both follow from sets already decided are not recomputed.
class KnownSets {
 public:
  // The verdicts implied for `set` (sorted) by the sets recorded so far.
  SetProperties implied(const std::vector<std::size_t>& set) const {
    return {controllable_.contains_one(set), stlc_.contains_one(set)};
  }

  void record(const std::vector<std::size_t>& set, const SetProperties& p, const SetProperties& known) {
    if (p.controllable && !known.controllable) controllable_.add(set);
    if (p.stlc && !known.stlc) stlc_.add(set);
  }

 private:
  // Recorded sets by size: a set can contain only smaller ones, or an equal one (of
  // its own size, containment is equality), so a request of sets of one size (the
  // minimal-set search) costs a lookup per set, not a scan of all recorded.
  class Found {
   public:
    void add(const std::vector<std::size_t>& set) {
      by_size_[set.size()].push_back(set);
      all_.insert(set);
    }
    bool contains_one(const std::vector<std::size_t>& set) const {
      if (all_.count(set)) return true;
      for (const auto& [size, sets] : by_size_) {
        if (size >= set.size()) break;
        for (const std::vector<std::size_t>& f : sets)
          if (std::includes(set.begin(), set.end(), f.begin(), f.end())) return true;
      }
      return false;
    }

   private:
    std::map<std::size_t, std::vector<std::vector<std::size_t>>> by_size_;
    std::set<std::vector<std::size_t>> all_;
  };
  Found controllable_, stlc_;
};

// Runs `decide` on each set unless monotonicity already settles it.
template <class Decide>
void decide_sets(const std::vector<std::vector<std::size_t>>& sets, PipelineVerdicts* out, Decide&& decide) {
  KnownSets known;
  std::vector<std::size_t> sorted;
  for (const std::vector<std::size_t>& s : sets) {
    sorted = s;
    std::sort(sorted.begin(), sorted.end());
    const SetProperties implied = known.implied(sorted);
    if (implied.controllable && implied.stlc) {
      out->sets.push_back(implied);
      ++out->sets_inferred;
      continue;
    }
    const SetProperties p = decide(s);
    known.record(sorted, p, implied);
    out->sets.push_back(p);
  }
}

// One arithmetic throughout (kRational or kDouble): every sign is decided.
template <class T>
PipelineVerdicts run_plain(const Case& c, const std::vector<std::vector<std::size_t>>& sets) {
  PipelineVerdicts out;
  const KernelInputs<T> k(c);
  const std::vector<std::array<int, 8>> plane_ids = constraint_planes(c);
  const std::vector<bool> used = used_contacts(c, sets);
  std::vector<ContactRays<T>> rays(c.contacts.size());
  for (std::size_t i = 0; i < c.contacts.size(); ++i) {
    if (!used[i]) continue;
    ++out.contacts;
    if (!contact_rays(k, c.contacts[i].line, plane_ids[i], &rays[i]))
      throw std::logic_error("pipeline_verdicts: undecided sign in a decided arithmetic");
  }
  std::vector<Vec3T<T>> g;
  std::vector<std::pair<std::size_t, std::size_t>> index;
  std::vector<GeneratorPlanes> planes;
  decide_sets(sets, &out, [&](const std::vector<std::size_t>& s) {
    set_generators(s, rays, &g, &index, &planes);
    return properties(span_facts(g, nullptr, &planes));
  });
  return out;
}

// The dual cone {v : g . v >= 0 for every generator g clipped so far} of a set's rays,
// in the filter. It starts as the dual of three independent rays of one contact (a
// pointed cone), so it stays pointed, and is kept as its extreme rays in cyclic order:
// none is {0}, one a ray, two a planar wedge, three or more a 3-dimensional cone.
// Each vertex is perpendicular to two non-parallel generators (their plane ids kept,
// see GeneratorPlanes), and facets[k] is the generator whose plane holds the edge from
// vertex k to vertex k + 1 (for a wedge: its arc), oriented into the cone.
//
// Orientation: for every edge (a, b) with facet f, det(f, a, b) has the sign
// `orientation` (the traversal direction; clipping keeps it). That is what lets a new
// vertex be a cross product of two generators instead of a combination of vertices:
// the point of the edge (a, b) on the plane h . v = 0 is
// orientation * sign(h . a) * (f x h), because det(f, a, f x h) = |f|^2 (h . a) when
// f . a = 0. Its error then does not grow with the number of clips.
//
// What the verdicts need of it (Prop. 4): the lineality space of cone(g) is the
// orthogonal complement of the dual's span, so it is a plane other than w = 0, or all
// of R^3, exactly when the dual is {0} or a ray u with u.x or u.y nonzero.
struct ClippedDual {
  struct Vertex {
    Vec3T<Bounded> v;
    GeneratorPlanes p, q;  ///< plane ids of the two generators v is perpendicular to
  };
  struct Facet {
    Vec3T<Bounded> g;
    GeneratorPlanes planes;
  };
  std::vector<Vertex> vertices;
  std::vector<Facet> facets;
  int orientation = 1;
  std::vector<int> translations;  ///< keys of the end-point translations clipped (translation_key)
};

// Buffers reused from clip to clip.
struct ClipScratch {
  std::vector<int> signs;
  std::vector<ClippedDual::Vertex> vertices;
  std::vector<ClippedDual::Facet> facets;
};

Vec3T<Bounded> cross_bounded(const Vec3T<Bounded>& a, const Vec3T<Bounded>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

int dot_sign_bounded(const Vec3T<Bounded>& a, const Vec3T<Bounded>& b) {
  const Bounded x[3] = {a.x, a.y, a.z}, y[3] = {b.x, b.y, b.z};
  return dot3_sign(x, y);
}

bool shares_plane(const GeneratorPlanes& h, const GeneratorPlanes& p, const GeneratorPlanes& q) {
  for (int x : h)
    if (x >= 0 && (p[0] == x || p[1] == x) && (q[0] == x || q[1] == x)) return true;
  return false;
}

// Clips the dual by h . v >= 0 (h a generator with plane ids hp). Returns false when a
// sign is beyond the filter; *d is then unspecified. A vertex perpendicular to two
// generators that share a plane with h is on h's plane exactly (the three generators
// lie on that plane), which no bound can certify.
bool clip_dual(ClippedDual* d, const Vec3T<Bounded>& h, const GeneratorPlanes& hp, ClipScratch* scratch) {
  std::vector<ClippedDual::Vertex>& V = d->vertices;
  std::vector<ClippedDual::Facet>& F = d->facets;
  const std::size_t m = V.size();
  if (m == 0) return true;
  std::vector<int>& s = scratch->signs;
  s.resize(m);
  bool pos = false, neg = false;
  for (std::size_t k = 0; k < m; ++k) {
    const int sk = shares_plane(hp, V[k].p, V[k].q) ? 0 : dot_sign_bounded(h, V[k].v);
    if (sk == kUncertainSign) return false;
    s[k] = sk;
    pos |= sk == 1;
    neg |= sk == -1;
  }
  if (!neg) return true;
  if (!pos) {  // what is left lies on h's plane: the vertices on it
    std::size_t zeros = 0, first = m;
    for (std::size_t k = 0; k < m; ++k)
      if (s[k] == 0) {
        if (first == m) first = k;
        ++zeros;
      }
    if (zeros == 0) {
      V.clear();
      F.clear();
    } else if (zeros == 1) {
      V[0] = V[first];
      V.resize(1);
      F.clear();
    } else if (zeros == 2 && m >= 3 && (s[(first + 1) % m] == 0 || (first == 0 && s[m - 1] == 0))) {
      // An edge of the cone on h's plane: the wedge of its two ends, in its order.
      const std::size_t k = s[(first + 1) % m] == 0 ? first : m - 1;
      const ClippedDual::Vertex a = V[k], b = V[(k + 1) % m];
      const ClippedDual::Facet f = F[k];
      V.assign({a, b});
      F.assign({f});
    } else {
      return false;  // not a face of a pointed cone: leave it to the exact path
    }
    return true;
  }
  // The point of the edge from vertex k on h's plane (see ClippedDual).
  auto crossing = [&](std::size_t k) {
    Vec3T<Bounded> x = cross_bounded(F[k].g, h);
    if (d->orientation * s[k] < 0) x = {-x.x, -x.y, -x.z};
    return ClippedDual::Vertex{x, F[k].planes, hp};
  };
  const ClippedDual::Facet cut{h, hp};
  std::vector<ClippedDual::Vertex>& out = scratch->vertices;
  std::vector<ClippedDual::Facet>& out_facets = scratch->facets;
  out.clear();
  out_facets.clear();
  if (m == 2) {  // a wedge with one end on each side: the kept end and the crossing, in order
    if (s[0] > 0) {
      out.push_back(V[0]);
      out.push_back(crossing(0));
    } else {
      out.push_back(crossing(0));
      out.push_back(V[1]);
    }
    out_facets.push_back(F[0]);
  } else {
    for (std::size_t k = 0; k < m; ++k) {
      const std::size_t j = k + 1 == m ? 0 : k + 1;
      if (s[k] >= 0) {
        out.push_back(V[k]);
        out_facets.push_back(s[k] == 0 && s[j] < 0 ? cut : F[k]);
      }
      if ((s[k] > 0 && s[j] < 0) || (s[k] < 0 && s[j] > 0)) {
        out.push_back(crossing(k));
        out_facets.push_back(s[k] > 0 ? cut : F[k]);
      }
    }
  }
  V.swap(out);
  F.swap(out_facets);
  return true;
}

// The key of an end-point translation ray (its vertex's plane id and its sign), or -1
// for any other ray: two contacts sharing a vertex have the very same translation.
template <class T>
int translation_key(const ContactRays<T>& c, std::size_t r) {
  return c.vertex[r] ? 2 * c.planes[r][0] + (c.negated[r] ? 1 : 0) : -1;
}

// Clips the dual by every ray of contact c but those in `skip` and translations already
// clipped. False when a sign is beyond the filter.
bool clip_by_contact(ClippedDual* d, const ContactRays<Bounded>& c, ClipScratch* scratch,
                     const std::array<std::size_t, 3>* skip = nullptr) {
  for (std::size_t r = 0; r < c.rays.size(); ++r) {
    if (skip && ((*skip)[0] == r || (*skip)[1] == r || (*skip)[2] == r)) continue;
    const int key = translation_key(c, r);
    if (key >= 0) {
      if (std::find(d->translations.begin(), d->translations.end(), key) != d->translations.end()) continue;
      d->translations.push_back(key);
    }
    if (!clip_dual(d, c.rays[r], c.planes[r], scratch)) return false;
  }
  return true;
}

// The filter, with rationals where it cannot decide: a contact whose rays it cannot
// decide is computed in rationals; a set's undecided signs are recomputed one by one
// from the exact rays of its contacts (computed when first needed). The exact rays of
// a contact correspond index by index to the filtered ones: the same kernel made the
// same decisions on the same pairs.
class FilteredRun {
 public:
  explicit FilteredRun(const Case& c, const std::vector<ContactStable>* stable = nullptr)
      : c_(c), stable_(stable), k_(c), plane_ids_(constraint_planes(c)), rays_(c.contacts.size()), exact_(c.contacts.size()),
        ready_(c.contacts.size(), false), undecided_(c.contacts.size(), false), summaries_(c.contacts.size()) {}

  // The verdicts of one request; contacts are prepared when a request first uses them.
  PipelineVerdicts run(const std::vector<std::vector<std::size_t>>& sets) {
    PipelineVerdicts out;
    const std::vector<bool> used = used_contacts(c_, sets);
    for (std::size_t i = 0; i < c_.contacts.size(); ++i) {
      if (!used[i]) continue;
      ++out.contacts;
      prepare(i);
      if (undecided_[i]) ++out.contacts_exact;
    }
    std::vector<Vec3T<Bounded>> g;
    std::vector<GeneratorPlanes> planes;
    decide_sets(sets, &out, [&](const std::vector<std::size_t>& s) {
      SetGenerators exact(this);
      set_generators(s, rays_, &g, &exact.index, &planes);
      const SpanFacts f = span_facts(g, &exact, &planes);
      if (!f.decided) throw std::logic_error("pipeline_verdicts: undecided with exact refinement");
      out.sets_exact += exact.asked;
      return properties(f);
    });
    return out;
  }

  // The verdicts of prefix + {l} for each l of `lasts` (PipelineSession::extensions).
  std::vector<SetProperties> extensions(const std::vector<std::size_t>& prefix, const std::vector<std::size_t>& lasts,
                                        std::size_t* by_span_facts) {
    for (std::size_t i : prefix) prepare(i);
    for (std::size_t i : lasts) prepare(i);
    std::vector<SetProperties> out;
    out.reserve(lasts.size());
    ClippedDual base;
    const bool clipped = prefix_dual(prefix, &base);
    // 1: a generator with w != 0 for certain; 0: none; kUncertainSign: undecided.
    auto either = [](int a, int b) { return (a == 1 || b == 1) ? 1 : (a == 0 && b == 0 ? 0 : kUncertainSign); };
    int prefix_rotation = 0;
    for (std::size_t i : prefix) prefix_rotation = either(prefix_rotation, summary(i).rotation);
    std::vector<std::size_t> set = prefix;
    set.push_back(0);
    for (std::size_t l : lasts) {
      set.back() = l;
      std::optional<SetProperties> p;
      if (clipped) p = clipped_verdicts(base, either(prefix_rotation, summary(l).rotation), rays_[l]);
      if (!p && by_span_facts) ++*by_span_facts;
      out.push_back(p ? *p : decide_one(set));
    }
    return out;
  }

 private:
  // What the clipping needs of a contact's filtered rays: whether one has w != 0
  // (1: for certain, 0: none has, kUncertainSign: undecided) and three rays with a
  // certainly nonzero determinant, if the filter finds them.
  struct ContactSummary {
    bool ready = false;
    int rotation = kUncertainSign;
    bool seeded = false;
    std::array<std::size_t, 3> seed{};
    int det = 0;
  };

  const ContactSummary& summary(std::size_t i) {
    ContactSummary& c = summaries_[i];
    if (c.ready) return c;
    c.ready = true;
    const std::vector<Vec3T<Bounded>>& r = rays_[i].rays;
    bool uncertain = false, rotation = false;
    for (const Vec3T<Bounded>& x : r) {
      const int z = x.z.sign();
      rotation |= z == 1 || z == -1;
      uncertain |= z == kUncertainSign;
    }
    c.rotation = rotation ? 1 : (uncertain ? kUncertainSign : 0);
    for (std::size_t a = 0; a < r.size() && !c.seeded; ++a)
      for (std::size_t b = a + 1; b < r.size() && !c.seeded; ++b) {
        const Vec3T<Bounded> u = cross_bounded(r[a], r[b]);
        for (std::size_t e = b + 1; e < r.size() && !c.seeded; ++e) {
          const int det = dot_sign_bounded(r[e], u);
          if (det == 1 || det == -1) c.seeded = true, c.seed = {a, b, e}, c.det = det;
        }
      }
    return c;
  }

  // The dual of the prefix's rays; false when the filter cannot build it this way.
  bool prefix_dual(const std::vector<std::size_t>& prefix, ClippedDual* d) {
    if (prefix.empty()) return false;
    const ContactSummary& first = summary(prefix[0]);
    if (!first.seeded) return false;
    const ContactRays<Bounded>& c = rays_[prefix[0]];
    const std::size_t i0 = first.seed[0], i1 = first.seed[1], i2 = first.seed[2];
    // With D = det(r0, r1, r2) > 0 the dual of the three is spanned by r1 x r2, r2 x r0
    // and r0 x r1 (each meets its own ray in D and the other two in 0); for D < 0 by
    // their negations. Consecutive vertices share the plane of one ray: the edge from
    // r1 x r2 to r2 x r0 lies on r2's, and det(r2, r1 x r2, r2 x r0) = D |r2|^2, so the
    // orientation is the sign of D (the negated vertices give the same determinant).
    auto vertex = [&](std::size_t a, std::size_t b) {
      Vec3T<Bounded> u = cross_bounded(c.rays[a], c.rays[b]);
      if (first.det < 0) u = {-u.x, -u.y, -u.z};
      return ClippedDual::Vertex{u, c.planes[a], c.planes[b]};
    };
    auto facet = [&](std::size_t a) { return ClippedDual::Facet{c.rays[a], c.planes[a]}; };
    d->vertices.assign({vertex(i1, i2), vertex(i2, i0), vertex(i0, i1)});
    d->facets.assign({facet(i2), facet(i0), facet(i1)});
    d->orientation = first.det;
    d->translations.clear();
    for (std::size_t r : first.seed) {
      const int key = translation_key(c, r);
      if (key >= 0) d->translations.push_back(key);
    }
    if (!clip_by_contact(d, c, &scratch_, &first.seed)) return false;
    for (std::size_t k = 1; k < prefix.size(); ++k)
      if (!clip_by_contact(d, rays_[prefix[k]], &scratch_)) return false;
    return true;
  }

  // The verdicts from the prefix's dual clipped by one more contact's rays, or nothing
  // when the filter cannot decide them. The set has rank 3 (its first contact has), so
  // Prop. 2's pair exists exactly when some generator has w != 0.
  std::optional<SetProperties> clipped_verdicts(const ClippedDual& base, int rotation, const ContactRays<Bounded>& last) {
    if (rotation == kUncertainSign) return std::nullopt;
    ClippedDual& d = extended_;
    d.vertices.assign(base.vertices.begin(), base.vertices.end());
    d.facets.assign(base.facets.begin(), base.facets.end());
    d.translations.assign(base.translations.begin(), base.translations.end());
    d.orientation = base.orientation;
    if (!clip_by_contact(&d, last, &scratch_)) return std::nullopt;
    SetProperties p;
    p.controllable = rotation == 1;
    if (d.vertices.empty()) {
      p.stlc = true;  // the dual is {0}: cone(g) is all of R^3
    } else if (d.vertices.size() == 1) {
      const Vec3T<Bounded>& u = d.vertices[0].v;
      const int sx = u.x.sign(), sy = u.y.sign();
      if (sx == 1 || sx == -1 || sy == 1 || sy == -1) p.stlc = true;
      else if (sx == kUncertainSign || sy == kUncertainSign) return std::nullopt;
    }
    return p;
  }

  // One set by the path of run(): span_facts, with exact refinement.
  SetProperties decide_one(const std::vector<std::size_t>& s) {
    std::vector<Vec3T<Bounded>> g;
    std::vector<GeneratorPlanes> planes;
    SetGenerators exact(this);
    set_generators(s, rays_, &g, &exact.index, &planes);
    const SpanFacts f = span_facts(g, &exact, &planes);
    if (!f.decided) throw std::logic_error("pipeline_verdicts: undecided with exact refinement");
    return properties(f);
  }

  // Contact i's rays in the filter, or converted from rationals where it cannot decide.
  void prepare(std::size_t i) {
    if (ready_[i]) return;
    ready_[i] = true;
    // The filter's bands, with the same exact values as over the whole support: from the
    // contact's exact region when the session has it, else over the four support points
    // where d . x is least and greatest for the two friction-cone edges
    // d = n +- mu J^T n that stable_bands uses (found exactly, filtered).
    const LineContact& l = c_.contacts[i].line;
    const StableRegion* region = stable_ && i < stable_->size() && (*stable_)[i].region ? &*(*stable_)[i].region : nullptr;
    if (region && region->mu == c_.mu && region->contact.a == l.a && region->contact.b == l.b &&
        region->bands.size() == 4) {
      // The exact region's bands are the kernel's (stable_bands_for): converted, not
      // recomputed.
      std::array<BandT<Bounded>, 4> bands;
      for (std::size_t k = 0; k < 4; ++k) {
        const StableBand& b = region->bands[k];
        bands[k] = {from_rational<Bounded>(b.normal), Bounded::From(b.low), Bounded::From(b.high), b.ccw_on_high_side};
      }
      if (contact_rays<Bounded>(k_, l, plane_ids_[i], &rays_[i], nullptr, &bands)) return;
    } else {
      std::vector<Vec2T<Bounded>> extremes;
      const Vec2 tangent{c_.mu * l.normal.y, -(c_.mu * l.normal.x)};
      for (const Vec2& d : {l.normal + tangent, l.normal - tangent}) {
        const Extremes e = c_.slider.support_extremes(d);
        extremes.push_back(k_.support[e.min]);
        extremes.push_back(k_.support[e.max]);
      }
      if (contact_rays(k_, l, plane_ids_[i], &rays_[i], &extremes)) return;
    }
    undecided_[i] = true;
    const ContactRays<Rational>& e = exact_rays(i);
    rays_[i] = ContactRays<Bounded>{{}, e.vertex, e.negated, e.planes};
    for (const Vec3T<Rational>& r : e.rays)
      rays_[i].rays.push_back({Bounded::From(r.x), Bounded::From(r.y), Bounded::From(r.z)});
  }

  // The exact generators of one set: (contact, ray) per generator.
  struct SetGenerators final : ExactGenerators {
    explicit SetGenerators(FilteredRun* run) : run(run) {}
    const Vec3T<Rational>& operator()(std::size_t i) const override {
      asked = 1;
      return run->exact_rays(index[i].first).rays[index[i].second];
    }
    FilteredRun* run;
    std::vector<std::pair<std::size_t, std::size_t>> index;
    mutable std::size_t asked = 0;
  };

  const ContactRays<Rational>& exact_rays(std::size_t i) {
    if (!exact_[i]) {
      if (!exact_inputs_) exact_inputs_.emplace(c_);
      exact_[i].emplace();
      contact_rays(*exact_inputs_, c_.contacts[i].line, plane_ids_[i], &*exact_[i]);
    }
    return *exact_[i];
  }

  const Case& c_;
  const std::vector<ContactStable>* stable_;
  KernelInputs<Bounded> k_;
  std::vector<std::array<int, 8>> plane_ids_;
  std::optional<KernelInputs<Rational>> exact_inputs_;
  std::vector<ContactRays<Bounded>> rays_;
  std::vector<std::optional<ContactRays<Rational>>> exact_;
  std::vector<bool> ready_, undecided_;
  std::vector<ContactSummary> summaries_;
  ClipScratch scratch_;
  ClippedDual extended_;
};

PipelineVerdicts run_filtered(const Case& c, const std::vector<std::vector<std::size_t>>& sets) {
  return FilteredRun(c).run(sets);
}

}  // namespace

struct PipelineSession::Impl {
  Impl(const Case& c, const std::vector<ContactStable>* stable) : run(c, stable) {}
  FilteredRun run;
};

PipelineSession::PipelineSession(const Case& c, const std::vector<ContactStable>* stable)
    : c_(c), impl_(std::make_unique<Impl>(c, stable)) {}

PipelineSession::~PipelineSession() = default;

PipelineVerdicts PipelineSession::verdicts(const std::vector<std::vector<std::size_t>>& sets) {
  check_sets(c_, sets);
  return impl_->run.run(sets);
}

std::vector<SetProperties> PipelineSession::extensions(const std::vector<std::size_t>& prefix,
                                                       const std::vector<std::size_t>& lasts,
                                                       std::size_t* by_span_facts) {
  if (prefix.empty()) throw std::invalid_argument("PipelineSession::extensions: empty prefix");
  check_sets(c_, {prefix, lasts});
  return impl_->run.extensions(prefix, lasts, by_span_facts);
}

PipelineVerdicts pipeline_verdicts(const Case& c, const std::vector<std::vector<std::size_t>>& sets,
                                   Arithmetic arithmetic) {
  check_sets(c, sets);
  switch (arithmetic) {
    case Arithmetic::kFiltered:
      return run_filtered(c, sets);
    case Arithmetic::kRational:
      return run_plain<Rational>(c, sets);
    case Arithmetic::kDouble:
      return run_plain<double>(c, sets);
  }
  throw std::invalid_argument("pipeline_verdicts: unknown arithmetic");
}

std::vector<std::size_t> line_contact_indices(const Case& c) {
  std::vector<std::size_t> lines;
  for (std::size_t i = 0; i < c.contacts.size(); ++i)
    if (c.contacts[i].type == ContactSpec::Type::kLine) lines.push_back(i);
  return lines;
}

std::vector<std::vector<std::size_t>> nonempty_subsets(const std::vector<std::size_t>& items) {
  std::vector<std::vector<std::size_t>> sets;
  for (std::size_t mask = 1; mask < (std::size_t{1} << items.size()); ++mask) {
    std::vector<std::size_t> set;
    for (std::size_t k = 0; k < items.size(); ++k)
      if (mask & (std::size_t{1} << k)) set.push_back(items[k]);
    sets.push_back(set);
  }
  std::stable_sort(sets.begin(), sets.end(), [](const auto& a, const auto& b) { return a.size() < b.size(); });
  return sets;
}

std::vector<std::vector<std::size_t>> singles_pairs_and_all(const Case& c) {
  const std::vector<std::size_t> lines = line_contact_indices(c);
  std::vector<std::vector<std::size_t>> sets;
  for (std::size_t a = 0; a < lines.size(); ++a) sets.push_back({lines[a]});
  for (std::size_t a = 0; a < lines.size(); ++a)
    for (std::size_t b = a + 1; b < lines.size(); ++b) sets.push_back({lines[a], lines[b]});
  if (lines.size() > 2) sets.push_back(lines);
  return sets;
}

}  // namespace pushcert
