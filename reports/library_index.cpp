#include "reports/library_index.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "reports/markup.h"

namespace pushcert {

namespace {

constexpr std::size_t kListedProblems = 200;

std::string page_name(std::size_t k) {
  char name[32];
  std::snprintf(name, sizeof name, "index-page-%04zu.html", k + 1);
  return name;
}

std::string head(const std::string& title) {
  return "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" + markup_escape(title) +
         "</title><style>" + report_stylesheet() +
         ".hists{display:flex;flex-wrap:wrap;gap:1em}.nav{margin:1em 0}</style></head><body>\n<h1>" +
         markup_escape(title) + "</h1>\n";
}

// The table of rows [begin, end).
std::string rows_table(const std::vector<IndexRow>& rows, std::size_t begin, std::size_t end) {
  std::ostringstream s;
  s << "<table><tr><th>part</th><th>line contacts</th><th>controllable</th><th>STLC</th><th>minimal STLC set</th>"
       "<th>margins</th><th>certificates</th></tr>\n";
  for (std::size_t i = begin; i < end; ++i) {
    const IndexRow& r = rows[i];
    s << "<tr><td>";
    if (r.report_link.empty())
      s << markup_escape(r.part);
    else
      s << "<a href=\"" << markup_escape(r.report_link) << "\">" << markup_escape(r.part) << "</a>";
    s << "</td>";
    if (!r.error.empty()) {
      s << "<td colspan=\"6\" class=\"no\">bad input: " << markup_escape(r.error) << "</td></tr>\n";
      continue;
    }
    s << "<td>" << r.line_contacts << "</td><td class=\"" << (r.controllable ? "yes" : "no") << "\">"
      << (r.controllable ? "yes" : "no") << "</td><td class=\"" << (r.stlc ? "yes" : "no") << "\">"
      << (r.stlc ? "yes" : "no") << "</td><td>" << (r.minimal_stlc.empty() ? "none" : markup_escape(r.minimal_stlc))
      << "</td><td>" << (r.margins.empty() ? "&mdash;" : markup_escape(r.margins)) << "</td><td>"
      << (r.all_checked ? "all accepted" : "REJECTED") << "</td></tr>\n";
  }
  s << "</table>\n";
  return s.str();
}

// A bar chart: one bar per bin with its count above it and its label below.
std::string histogram_svg(const std::string& title, const std::vector<std::string>& labels,
                          const std::vector<std::size_t>& counts) {
  const double width = 380, height = 180, left = 10, bottom = 150, top = 34;
  const std::size_t most = std::max<std::size_t>(1, *std::max_element(counts.begin(), counts.end()));
  const double bar = (width - 2 * left) / static_cast<double>(counts.size());
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"histogram\" viewBox=\"0 0 " << width << " " << height
    << "\" width=\"" << width << "\" height=\"" << height << "\" font-family=\"sans-serif\" font-size=\"10\">"
    << "<title>" << markup_escape(title) << "</title><text x=\"" << left << "\" y=\"14\" font-size=\"12\" "
    << "font-weight=\"bold\">" << markup_escape(title) << "</text>";
  for (std::size_t k = 0; k < counts.size(); ++k) {
    const double h = (bottom - top) * static_cast<double>(counts[k]) / static_cast<double>(most);
    const double x = left + bar * static_cast<double>(k);
    s << "<rect x=\"" << svg_whole(x + 1) << "\" y=\"" << svg_whole(bottom - h) << "\" width=\""
      << svg_whole(std::max(1.0, bar - 2)) << "\" height=\"" << svg_whole(h) << "\" fill=\"#3b6fb6\"/>";
    if (counts[k] > 0)
      s << "<text x=\"" << svg_whole(x + bar / 2) << "\" y=\"" << svg_whole(bottom - h - 3)
        << "\" text-anchor=\"middle\">" << counts[k] << "</text>";
    s << "<text x=\"" << svg_whole(x + bar / 2) << "\" y=\"" << svg_whole(bottom + 12) << "\" text-anchor=\"middle\""
      << (labels.size() > 10 ? " font-size=\"8\"" : "") << ">" << markup_escape(labels[k]) << "</text>";
  }
  s << "<path d=\"M" << left << " " << bottom << "H" << width - left << "\" stroke=\"#555\"/></svg>\n";
  return s.str();
}

std::string shown(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

// The histograms of the summary, from the analysed parts.
std::string histograms(const std::vector<IndexRow>& rows) {
  std::vector<const IndexRow*> good;
  for (const IndexRow& r : rows)
    if (r.error.empty()) good.push_back(&r);
  if (good.empty()) return "";
  std::string out = "<div class=\"hists\">\n";
  // Line contacts per part: one bin per count up to 20 of them, else 16 equal ranges.
  std::size_t lo = good.front()->line_contacts, hi = lo;
  for (const IndexRow* r : good) lo = std::min(lo, r->line_contacts), hi = std::max(hi, r->line_contacts);
  const std::size_t span = hi - lo + 1, step = span <= 20 ? 1 : (span + 15) / 16;
  std::vector<std::string> labels;
  std::vector<std::size_t> counts((span + step - 1) / step, 0);
  for (std::size_t b = 0; b < counts.size(); ++b) {
    const std::size_t from = lo + b * step, to = std::min(hi, from + step - 1);
    labels.push_back(from == to ? std::to_string(from) : std::to_string(from) + "-" + std::to_string(to));
  }
  for (const IndexRow* r : good) ++counts[(r->line_contacts - lo) / step];
  out += histogram_svg("line contacts per part", labels, counts);
  // The size of the smallest STLC set.
  labels = {"none", "1", "2", "3", "4", "5+"};
  counts.assign(6, 0);
  for (const IndexRow* r : good) ++counts[std::min<std::size_t>(r->minimal_stlc_size, 5)];
  out += histogram_svg("contacts of the smallest STLC set", labels, counts);
  // The friction margin of that set, as a share of mu: how much of mu may be lost.
  labels.clear();
  counts.assign(11, 0);
  for (int b = 0; b < 10; ++b) labels.push_back(shown(b / 10.0));
  labels.push_back("none");
  for (const IndexRow* r : good) {
    if (r->delta_fraction < 0) ++counts[10];
    else ++counts[std::min<std::size_t>(9, static_cast<std::size_t>(r->delta_fraction * 10))];
  }
  out += histogram_svg("friction margin delta / mu (bins of 0.1)", labels, counts);
  // The COF margin, on a logarithmic scale: ten bins from the smallest to the largest.
  double emin = 0, emax = 0;
  std::size_t with = 0;
  for (const IndexRow* r : good)
    if (r->epsilon > 0) {
      emin = with ? std::min(emin, r->epsilon) : r->epsilon;
      emax = with ? std::max(emax, r->epsilon) : r->epsilon;
      ++with;
    }
  if (with > 0) {
    const double a = std::log10(emin), b = std::log10(emax), w = b > a ? (b - a) / 10 : 1;
    labels.clear();
    counts.assign(11, 0);
    for (int k = 0; k < 10; ++k) labels.push_back(shown(std::pow(10.0, a + k * w)));
    labels.push_back("none");
    for (const IndexRow* r : good) {
      if (r->epsilon <= 0) ++counts[10];
      else ++counts[std::min<std::size_t>(9, static_cast<std::size_t>((std::log10(r->epsilon) - a) / w))];
    }
    out += histogram_svg("COF margin epsilon (logarithmic bins)", labels, counts);
  }
  return out + "</div>\n";
}

// The parts that need a look, by name, the first kListedProblems of each kind.
std::string problems(const std::vector<IndexRow>& rows) {
  std::vector<const IndexRow*> bad, rejected;
  for (const IndexRow& r : rows) {
    if (!r.error.empty()) bad.push_back(&r);
    else if (!r.all_checked) rejected.push_back(&r);
  }
  std::ostringstream s;
  auto list = [&](const std::vector<const IndexRow*>& found, const char* what, bool with_error) {
    if (found.empty()) return;
    s << "<h2>" << what << " (" << found.size() << ")</h2>\n<ul>\n";
    for (std::size_t k = 0; k < std::min(found.size(), kListedProblems); ++k) {
      const IndexRow& r = *found[k];
      s << "<li>";
      if (r.report_link.empty()) s << markup_escape(r.part);
      else s << "<a href=\"" << markup_escape(r.report_link) << "\">" << markup_escape(r.part) << "</a>";
      if (with_error) s << ": " << markup_escape(r.error);
      s << "</li>\n";
    }
    s << "</ul>\n";
    if (found.size() > kListedProblems)
      s << "<p>and " << found.size() - kListedProblems << " more, in the rows below.</p>\n";
  };
  list(rejected, "Parts with a certificate the checker REJECTED", false);
  list(bad, "Parts rejected as bad input", true);
  return s.str();
}

const char* kMarginsNote =
    "<p>Margins of the minimal STLC set (<code>pushcert design</code>): STLC holds with Stable's "
    "guaranteed pushes for every friction coefficient down to mu - delta, and for every center of friction "
    "within epsilon of the nominal one (a sound lower bound); bisection to mu/1024 and to the hull limit/1024.</p>\n";

}  // namespace

std::vector<IndexPage> library_index(const std::string& title, const std::vector<IndexRow>& rows,
                                     std::size_t rows_per_page) {
  rows_per_page = std::max<std::size_t>(1, rows_per_page);
  std::size_t good = 0, controllable = 0, stlc = 0, rejected = 0;
  for (const IndexRow& r : rows) {
    good += r.error.empty();
    controllable += r.error.empty() && r.controllable;
    stlc += r.error.empty() && r.stlc;
    rejected += r.error.empty() && !r.all_checked;
  }
  std::ostringstream s;
  s << head(title);
  s << "<p>" << rows.size() << " parts: " << good << " analysed, " << rows.size() - good
    << " rejected as bad input; " << controllable << " controllable and " << stlc
    << " STLC with all their line contacts; "
    << (rejected ? std::to_string(rejected) + " with a certificate that pushcert-check REJECTED"
                 : std::string("every certificate was re-checked and accepted by pushcert-check"))
    << ". Verdicts with all line contacts together.</p>\n";
  s << problems(rows) << "<h2>Summary</h2>\n" << histograms(rows);
  std::vector<IndexPage> pages;
  const bool paged = rows.size() > rows_per_page;
  if (!paged) {
    s << "<h2>Parts</h2>\n" << rows_table(rows, 0, rows.size()) << kMarginsNote << "</body></html>\n";
    pages.push_back({"index.html", s.str()});
    return pages;
  }
  const std::size_t count = (rows.size() + rows_per_page - 1) / rows_per_page;
  s << "<h2>Parts</h2>\n<p>" << rows.size() << " parts on " << count << " pages of " << rows_per_page
    << ", in the order of their file names.</p>\n<table><tr><th>page</th><th>parts</th><th>from</th><th>to</th></tr>\n";
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t begin = k * rows_per_page, end = std::min(rows.size(), begin + rows_per_page);
    s << "<tr><td><a href=\"" << page_name(k) << "\">page " << k + 1 << "</a></td><td>" << end - begin << "</td><td>"
      << markup_escape(rows[begin].part) << "</td><td>" << markup_escape(rows[end - 1].part) << "</td></tr>\n";
  }
  s << "</table>\n" << kMarginsNote << "</body></html>\n";
  pages.push_back({"index.html", s.str()});
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t begin = k * rows_per_page, end = std::min(rows.size(), begin + rows_per_page);
    std::ostringstream p;
    p << head(title + ", page " + std::to_string(k + 1) + " of " + std::to_string(count));
    std::ostringstream nav;
    nav << "<p class=\"nav\">";
    if (k > 0) nav << "<a href=\"" << page_name(k - 1) << "\">&larr; page " << k << "</a> | ";
    nav << "<a href=\"index.html\">the index</a>";
    if (k + 1 < count) nav << " | <a href=\"" << page_name(k + 1) << "\">page " << k + 2 << " &rarr;</a>";
    nav << "</p>\n";
    p << nav.str() << rows_table(rows, begin, end) << nav.str() << "</body></html>\n";
    pages.push_back({page_name(k), p.str()});
  }
  return pages;
}

}  // namespace pushcert
