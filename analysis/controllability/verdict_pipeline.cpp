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

template <class T>
bool contact_rays(const KernelInputs<T>& k, const LineContact& l, const std::array<int, 8>& plane_ids,
                  ContactRays<T>* out) {
  std::vector<RaySource> sources;
  if (!stable_cone_rays(stable_halfspace_normals(stable_bands(k.input(l))), &out->rays, &sources)) return false;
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

// The filter, with rationals where it cannot decide: a contact whose rays it cannot
// decide is computed in rationals; a set's undecided signs are recomputed one by one
// from the exact rays of its contacts (computed when first needed). The exact rays of
// a contact correspond index by index to the filtered ones: the same kernel made the
// same decisions on the same pairs.
class FilteredRun {
 public:
  explicit FilteredRun(const Case& c)
      : c_(c), k_(c), plane_ids_(constraint_planes(c)), rays_(c.contacts.size()), exact_(c.contacts.size()),
        ready_(c.contacts.size(), false), undecided_(c.contacts.size(), false) {}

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

 private:
  // Contact i's rays in the filter, or converted from rationals where it cannot decide.
  void prepare(std::size_t i) {
    if (ready_[i]) return;
    ready_[i] = true;
    if (contact_rays(k_, c_.contacts[i].line, plane_ids_[i], &rays_[i])) return;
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
  KernelInputs<Bounded> k_;
  std::vector<std::array<int, 8>> plane_ids_;
  std::optional<KernelInputs<Rational>> exact_inputs_;
  std::vector<ContactRays<Bounded>> rays_;
  std::vector<std::optional<ContactRays<Rational>>> exact_;
  std::vector<bool> ready_, undecided_;
};

PipelineVerdicts run_filtered(const Case& c, const std::vector<std::vector<std::size_t>>& sets) {
  return FilteredRun(c).run(sets);
}

}  // namespace

struct PipelineSession::Impl {
  explicit Impl(const Case& c) : run(c) {}
  FilteredRun run;
};

PipelineSession::PipelineSession(const Case& c) : c_(c), impl_(std::make_unique<Impl>(c)) {}

PipelineSession::~PipelineSession() = default;

PipelineVerdicts PipelineSession::verdicts(const std::vector<std::vector<std::size_t>>& sets) {
  check_sets(c_, sets);
  return impl_->run.run(sets);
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
