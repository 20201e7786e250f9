#define BOOST_TEST_MODULE verdict_pipeline
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <random>
#include <string>

#include "analysis/controllability/controllability.h"
#include "analysis/controllability/verdict_pipeline.h"
#include "analysis/stable_analysis.h"
#include "geometry/polygon.h"
#include "reports/case_reader.h"
#include "tests/support/degenerate_cases.h"
#include "tests/support/process.h"

// The fast pipeline (filtered, with exact refinement) against the same kernel in
// rationals and against the independent exact implementation (set_properties:
// PolyhedralCone and the lineality space), on the bundled cases and on random and
// deliberately symmetric polygons, where the filter must fall back, and on the
// near-degenerate families of the differential campaign (tests/bench/differential_bench).

using namespace pushcert;

namespace {

std::size_t line_contacts(const Case& c) {
  std::size_t n = 0;
  for (const ContactSpec& s : c.contacts) n += s.type == ContactSpec::Type::kLine;
  return n;
}

std::vector<std::vector<std::size_t>> all_subsets(const Case& c) { return nonempty_subsets(line_contact_indices(c)); }

// Every arithmetic's exact answer equals set_properties'. Returns the filter's
// fallback counts.
PipelineVerdicts check_case(const Case& c, const std::vector<std::vector<std::size_t>>& sets) {
  const std::vector<ContactStable> stable = analyze_stable(c);
  const PipelineVerdicts f = pipeline_verdicts(c, sets, Arithmetic::kFiltered);
  const PipelineVerdicts q = pipeline_verdicts(c, sets, Arithmetic::kRational);
  BOOST_TEST_REQUIRE(f.sets.size() == sets.size());
  BOOST_TEST_REQUIRE(q.sets.size() == sets.size());
  for (std::size_t s = 0; s < sets.size(); ++s) {
    const SetProperties want = set_properties(stable, sets[s]);
    BOOST_TEST_REQUIRE(f.sets[s].controllable == want.controllable, c.name << " set " << s);
    BOOST_TEST_REQUIRE(f.sets[s].stlc == want.stlc, c.name << " set " << s);
    BOOST_TEST_REQUIRE(q.sets[s].controllable == want.controllable, c.name << " set " << s);
    BOOST_TEST_REQUIRE(q.sets[s].stlc == want.stlc, c.name << " set " << s);
  }
  return f;
}

Case polygon_case(const std::vector<Vec2>& v, const std::string& mu) {
  std::string vertices, contacts;
  for (std::size_t k = 0; k < v.size(); ++k) {
    vertices += (k ? "," : "") + std::string("[") + to_string(v[k].x) + "," + to_string(v[k].y) + "]";
    contacts += (k ? "," : "") + std::string(R"({"id": "e)") + std::to_string(k) + R"(", "type": "line", "edge": )" +
                std::to_string(k) + "}";
  }
  return read_case(R"({"name": "generated", "slider": {"vertices": [)" + vertices + R"(]}, "mu": ")" + mu +
                   R"(", "contacts": [)" + contacts + "]}");
}

}  // namespace

BOOST_AUTO_TEST_CASE(bundled_cases_agree_on_every_subset) {
  int checked = 0;
  for (const std::string& dir : {std::string(PUSHCERT_CASES_DIR), std::string(PUSHCERT_CASES_DIR) + "/library"}) {
    for (const std::filesystem::path& file : test::json_files(dir)) {
      const Case c = read_case_file(file.string());
      if (c.slider.circle() || line_contacts(c) == 0 || line_contacts(c) > 8) continue;
      check_case(c, all_subsets(c));
      ++checked;
    }
  }
  BOOST_TEST(checked >= 25);
}

BOOST_AUTO_TEST_CASE(symmetric_parts_need_and_get_the_exact_fallback) {
  // A centred rectangle at mu = 1/2: Stable's rays are tight at three constraints,
  // which no filter can certify; the rational fallback must give the same verdicts.
  const Case rect = polygon_case({{Rational(0), Rational(0)}, {Rational(4), Rational(0)},
                                  {Rational(4), Rational(2)}, {Rational(0), Rational(2)}}, "1/2");
  const PipelineVerdicts f = check_case(rect, all_subsets(rect));
  BOOST_TEST(f.contacts_exact > 0);
  BOOST_TEST(f.sets_exact > 0);
  // A regular-ish octagon with coordinates in {-2, -1, 1, 2}.
  std::vector<Vec2> oct;
  for (auto [x, y] : {std::pair{2, -1}, {2, 1}, {1, 2}, {-1, 2}, {-2, 1}, {-2, -1}, {-1, -2}, {1, -2}})
    oct.push_back({Rational(x), Rational(y)});
  check_case(polygon_case(oct, "1/3"), singles_pairs_and_all(polygon_case(oct, "1/3")));
  check_case(polygon_case(oct, "0"), singles_pairs_and_all(polygon_case(oct, "0")));
}

BOOST_AUTO_TEST_CASE(random_polygons_agree, *boost::unit_test::timeout(120)) {
  std::mt19937 rng(424242);
  std::uniform_int_distribution<int> count(3, 14), coord(-40, 40), mu_num(0, 12);
  int parts = 0;
  std::size_t sets = 0;
  while (parts < 150) {
    std::vector<Vec2> pts;
    for (int k = 0, n = count(rng); k < n; ++k) pts.push_back({Rational(coord(rng)), Rational(coord(rng))});
    const std::vector<Vec2> hull = convex_hull(pts);
    if (hull.size() < 3) continue;
    const Case c = polygon_case(hull, to_string(Rational(mu_num(rng), 8)));
    const std::vector<std::vector<std::size_t>> s = singles_pairs_and_all(c);
    check_case(c, s);
    sets += s.size();
    ++parts;
  }
  BOOST_TEST(sets > 2500);
}

// Twelve instances of each near-degenerate family (collinear vertices, tiny edges,
// huge and tiny coordinates, mu near 0, the COF near the hull): every one reads, both
// exact arithmetics give set_properties' verdicts, the filter falls back to GMP in every
// family but the mixed one, and plain doubles get some verdicts wrong (these instances
// are hard for rounding: a campaign that found no double error would prove nothing).
BOOST_AUTO_TEST_CASE(near_degenerate_families_agree, *boost::unit_test::timeout(300)) {
  constexpr std::size_t kPerFamily = 12;
  std::size_t fallbacks[test::kDegenerateFamilies] = {}, double_wrong = 0, sets = 0;
  for (std::size_t i = 0; i < kPerFamily * test::kDegenerateFamilies; ++i) {
    const test::DegenerateCase d = test::degenerate_case(7, i);
    BOOST_TEST_CONTEXT(test::degenerate_family_name(d.family) << " instance " << i << ": " << d.text) {
      Case c = [&] {
        try {
          return read_case(d.text);
        } catch (const std::exception& e) {
          BOOST_FAIL("does not read: " << e.what());
          throw;
        }
      }();
      const std::vector<std::vector<std::size_t>> s = singles_pairs_and_all(c);
      const PipelineVerdicts f = check_case(c, s);
      fallbacks[d.family] += f.contacts_exact + f.sets_exact;
      const PipelineVerdicts dbl = pipeline_verdicts(c, s, Arithmetic::kDouble);
      for (std::size_t k = 0; k < s.size(); ++k)
        double_wrong += dbl.sets[k].stlc != f.sets[k].stlc || dbl.sets[k].controllable != f.sets[k].controllable;
      sets += s.size();
    }
  }
  for (std::size_t family = 0; family + 1 < test::kDegenerateFamilies; ++family)
    BOOST_TEST(fallbacks[family] > 0u, test::degenerate_family_name(family));
  BOOST_TEST(double_wrong > 0u);
  BOOST_TEST_MESSAGE(sets << " sets; plain doubles wrong on " << double_wrong);
}

BOOST_AUTO_TEST_CASE(the_benchmark_sets_are_singles_pairs_and_all) {
  std::vector<Vec2> tri{{Rational(0), Rational(0)}, {Rational(3), Rational(0)}, {Rational(0), Rational(3)}};
  const std::vector<std::vector<std::size_t>> s = singles_pairs_and_all(polygon_case(tri, "1/2"));
  const std::vector<std::vector<std::size_t>> want{{0}, {1}, {2}, {0, 1}, {0, 2}, {1, 2}, {0, 1, 2}};
  BOOST_TEST((s == want));
}

BOOST_AUTO_TEST_CASE(bad_requests_are_refused) {
  const Case rect = polygon_case({{Rational(0), Rational(0)}, {Rational(4), Rational(0)},
                                  {Rational(4), Rational(2)}, {Rational(0), Rational(2)}}, "1/2");
  BOOST_CHECK_THROW(pipeline_verdicts(rect, {{0, 7}}), std::invalid_argument);
  const Case points = read_case_file(std::string(PUSHCERT_CASES_DIR) + "/disk.json");
  BOOST_CHECK_THROW(pipeline_verdicts(points, {{0}}), std::invalid_argument);
}

// A session answers each of several requests as pipeline_verdicts does alone, with the
// same counts, whatever the requests before it prepared: requests in sizes, one set at a
// time, repeated, and on the fallback cases (the rectangle's tight rays).
BOOST_AUTO_TEST_CASE(a_session_answers_each_request_as_alone) {
  std::vector<Case> cases;
  cases.push_back(polygon_case({{Rational(0), Rational(0)}, {Rational(4), Rational(0)},
                                {Rational(4), Rational(2)}, {Rational(0), Rational(2)}}, "1/2"));
  std::mt19937 rng(77);
  std::uniform_int_distribution<int> count(5, 12), coord(-30, 30), mu_num(1, 8);
  while (cases.size() < 20) {
    std::vector<Vec2> pts;
    for (int k = 0, n = count(rng); k < n; ++k) pts.push_back({Rational(coord(rng)), Rational(coord(rng))});
    const std::vector<Vec2> hull = convex_hull(pts);
    if (hull.size() >= 4) cases.push_back(polygon_case(hull, to_string(Rational(mu_num(rng), 8))));
  }
  for (const Case& c : cases) {
    std::vector<std::vector<std::vector<std::size_t>>> requests;
    const std::vector<std::size_t> lines = line_contact_indices(c);
    requests.push_back({{lines[1], lines[2]}});  // a few contacts first
    std::vector<std::vector<std::size_t>> by_size[4];
    for (const std::vector<std::size_t>& s : nonempty_subsets(lines))
      if (s.size() <= 3) by_size[s.size()].push_back(s);
    for (std::size_t k = 1; k <= 3; ++k) requests.push_back(by_size[k]);
    requests.push_back(singles_pairs_and_all(c));
    requests.push_back(by_size[2]);  // again
    PipelineSession session(c);
    for (const auto& sets : requests) {
      const PipelineVerdicts alone = pipeline_verdicts(c, sets);
      const PipelineVerdicts kept = session.verdicts(sets);
      BOOST_TEST_REQUIRE(kept.sets.size() == alone.sets.size());
      for (std::size_t s = 0; s < sets.size(); ++s) {
        BOOST_TEST_REQUIRE(kept.sets[s].controllable == alone.sets[s].controllable);
        BOOST_TEST_REQUIRE(kept.sets[s].stlc == alone.sets[s].stlc);
      }
      BOOST_TEST(kept.contacts == alone.contacts);
      BOOST_TEST(kept.contacts_exact == alone.contacts_exact);
      BOOST_TEST(kept.sets_exact == alone.sets_exact);
      BOOST_TEST(kept.sets_inferred == alone.sets_inferred);
    }
  }
  PipelineSession bad(cases.front());
  BOOST_CHECK_THROW(bad.verdicts({{99}}), std::invalid_argument);
}

// Sets whose verdicts follow from a smaller or equal set decided earlier in the request
// are inferred, never recomputed, and get that set's verdicts; a set of the same size
// that is not equal, or an earlier larger set, implies nothing.
BOOST_AUTO_TEST_CASE(verdicts_implied_by_earlier_sets_are_inferred) {
  const Case rect = polygon_case({{Rational(0), Rational(0)}, {Rational(4), Rational(0)},
                                  {Rational(4), Rational(2)}, {Rational(0), Rational(2)}}, "1/2");
  // Opposite edges 0 and 2 of a rectangle are STLC (Theorem 7).
  const PipelineVerdicts whole = pipeline_verdicts(rect, {{0, 2}});
  BOOST_TEST_REQUIRE(whole.sets[0].stlc);
  const PipelineVerdicts v = pipeline_verdicts(rect, {{0, 1, 2, 3}, {0, 2}, {0, 2}, {2, 0}, {0, 1, 2}, {1, 3}, {0, 2, 3}});
  BOOST_TEST(v.sets_inferred == 4u);  // the repeats of {0, 2}, in either order, and its two supersets after it
  for (std::size_t s : {0u, 1u, 2u, 3u, 4u, 6u}) BOOST_TEST(v.sets[s].stlc);
  const PipelineVerdicts alone = pipeline_verdicts(rect, {{1, 3}});
  BOOST_TEST(v.sets[5].stlc == alone.sets[0].stlc);
  BOOST_TEST(v.sets[5].controllable == alone.sets[0].controllable);
}

namespace {

// Every set prefix + {l} (l after the prefix's last contact) for the prefixes of up to
// `max_prefix` contacts, by PipelineSession::extensions against pipeline_verdicts in
// rationals. Counts the sets, those decided by the clipping, and the STLC ones.
struct ExtensionCounts {
  std::size_t sets = 0, clipped = 0, stlc = 0, controllable = 0;
};

void check_extensions(const Case& c, std::size_t max_prefix, ExtensionCounts* n) {
  const std::vector<std::size_t> lines = line_contact_indices(c);
  std::vector<std::vector<std::size_t>> prefixes;
  for (const std::vector<std::size_t>& s : nonempty_subsets(std::vector<std::size_t>(lines.begin(), lines.end() - 1)))
    if (s.size() <= max_prefix) prefixes.push_back(s);
  PipelineSession session(c);
  for (const std::vector<std::size_t>& prefix : prefixes) {
    std::vector<std::size_t> lasts;
    std::vector<std::vector<std::size_t>> sets;
    for (std::size_t l : lines)
      if (l > prefix.back()) {
        lasts.push_back(l);
        sets.push_back(prefix);
        sets.back().push_back(l);
      }
    std::size_t by_span_facts = 0;
    const std::vector<SetProperties> got = session.extensions(prefix, lasts, &by_span_facts);
    const PipelineVerdicts want = pipeline_verdicts(c, sets, Arithmetic::kRational);
    BOOST_TEST_REQUIRE(got.size() == sets.size());
    for (std::size_t s = 0; s < sets.size(); ++s) {
      BOOST_TEST_REQUIRE(got[s].controllable == want.sets[s].controllable, c.name << " prefix size " << prefix.size());
      BOOST_TEST_REQUIRE(got[s].stlc == want.sets[s].stlc, c.name << " prefix size " << prefix.size());
      n->stlc += got[s].stlc;
      n->controllable += got[s].controllable;
    }
    n->sets += sets.size();
    n->clipped += sets.size() - by_span_facts;
  }
}

}  // namespace

BOOST_AUTO_TEST_CASE(extensions_of_the_square_are_its_known_pairs) {
  // Each edge of the square is controllable alone (Theorem 5); only opposing edges are
  // STLC together: {bottom, top}.
  const Case sq = polygon_case({{Rational(-1), Rational(-1)}, {Rational(1), Rational(-1)},
                                {Rational(1), Rational(1)}, {Rational(-1), Rational(1)}}, "1/2");
  PipelineSession session(sq);
  const std::vector<SetProperties> v = session.extensions({0}, {1, 2, 3});
  BOOST_TEST_REQUIRE(v.size() == 3u);
  BOOST_TEST((v[0].controllable && v[1].controllable && v[2].controllable));
  BOOST_TEST(!v[0].stlc);
  BOOST_TEST(v[1].stlc);
  BOOST_TEST(!v[2].stlc);
  const std::vector<SetProperties> all = session.extensions({0, 1, 2}, {3});
  BOOST_TEST((all[0].controllable && all[0].stlc));
  // Frictionless, Stable only translates: nothing is controllable or STLC.
  const Case still = polygon_case({{Rational(-1), Rational(-1)}, {Rational(1), Rational(-1)},
                                   {Rational(1), Rational(1)}, {Rational(-1), Rational(1)}}, "0");
  PipelineSession none(still);
  for (const SetProperties& p : none.extensions({0}, {1, 2, 3})) BOOST_TEST((!p.controllable && !p.stlc));
  BOOST_CHECK_THROW(session.extensions({}, {1}), std::invalid_argument);
  BOOST_CHECK_THROW(session.extensions({0}, {9}), std::invalid_argument);
}

// Random convex polygons and the near-degenerate families (huge and tiny coordinates,
// collinear vertices, tiny edges, mu near 0, the COF near the hull), prefixes of one to
// three contacts: the clipped duals give the verdicts of the rational kernel. Most sets
// must be decided by the clipping itself (else this would only test the fallback), some
// by the fallback, and the sample must hold STLC and non-STLC sets alike (a constant
// answer fails).
BOOST_AUTO_TEST_CASE(extensions_agree_with_the_rational_kernel, *boost::unit_test::timeout(300)) {
  ExtensionCounts random, degenerate;
  std::mt19937 rng(20261220);
  std::uniform_int_distribution<int> count(4, 16), coord(-200, 200), mu_num(0, 12);
  for (int parts = 0; parts < 100;) {
    std::vector<Vec2> pts;
    for (int k = 0, n = count(rng); k < n; ++k) pts.push_back({Rational(coord(rng)), Rational(coord(rng))});
    const std::vector<Vec2> hull = convex_hull(pts);
    if (hull.size() < 4) continue;
    check_extensions(polygon_case(hull, to_string(Rational(mu_num(rng), 8))), hull.size() <= 9 ? 3 : 2, &random);
    ++parts;
  }
  for (std::size_t i = 0; i < 6 * test::kDegenerateFamilies; ++i) {
    const test::DegenerateCase d = test::degenerate_case(11, i);
    BOOST_TEST_CONTEXT(test::degenerate_family_name(d.family) << " instance " << i << ": " << d.text) {
      check_extensions(read_case(d.text), 2, &degenerate);
    }
  }
  for (const std::filesystem::path& file : test::json_files(std::string(PUSHCERT_CASES_DIR) + "/library")) {
    const Case c = read_case_file(file.string());
    if (!c.slider.circle() && line_contacts(c) >= 2) check_extensions(c, line_contacts(c) <= 12 ? 2 : 1, &degenerate);
  }
  BOOST_TEST_MESSAGE("random: " << random.sets << " sets, " << random.clipped << " clipped, " << random.stlc
                                << " STLC; degenerate and bundled: " << degenerate.sets << " sets, "
                                << degenerate.clipped << " clipped");
  BOOST_TEST(random.sets > 4000u);
  BOOST_TEST(random.clipped * 10 > random.sets * 8);
  BOOST_TEST(degenerate.clipped < degenerate.sets);
  BOOST_TEST(degenerate.clipped > 0u);
  BOOST_TEST(random.stlc > 0u);
  BOOST_TEST(random.stlc < random.sets);
  BOOST_TEST(random.controllable < random.sets);
}
