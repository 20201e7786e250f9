// pushcert-check: the independent certificate checker (docs/certificates.md). It reads
// the case with GMP rationals, recomputes the canonical case text, its SHA-256 and the
// eight band half-spaces of Stable for each contact of the certificate's set, and checks
// every witness with exact arithmetic. It shares no code with the pushcert libraries.
// This file is the command around the checks (checker.h; main.cpp is the program): reading
// the files, the order of the checks and --batch. The checks are by kind of certificate:
// certificate_reading.h reads the line-contact and point-contact certificates,
// line_check.h and point_check.h check them, refutation_check.h and region_check.h read
// and check refutations and certified regions.
//
// Exit codes: 0 all claims established, 1 bad usage, 2 malformed, 3 refuted, 4 wrong case.
// `pushcert-check --batch LIST` checks many certificates in one process, one verdict line
// each, with exactly the verdicts of one run per certificate (run_batch below).
// Order: both files are parsed (2), then the fingerprint is compared (4), then the rest of
// the certificate's form is read (2), then the witnesses are checked (3).
//
// Four kinds of certificate: line-contact sets (no "kind", or "kind": "line"), checked
// against the band half-spaces of Stable; point-contact sets ("kind": "point",
// Section 3.2: Prop. 5, Theorems 2 and 3), checked against the wrench pieces of the
// point-type contacts; the adversary's refutations ("kind": "refutation", written
// by pushcert probe --json), checked against the support region and the composite
// friction cone; and certified regions ("kind": "certified_region", written by
// pushcert enlarge), checked in region_check.cpp.
//
// Debugging hooks: --sha256 FILE, --canonical CASE.json, --fingerprint CASE.json,
// --halfspaces CASE.json (bands and the eight primitive half-spaces of every line contact),
// --generators CASE.json (the wrench generators of every point-type contact; a disk's
// boundary has none: "no_generators ID (a disk's boundary[, pure only])").
//
// Disk sliders (docs/certificates.md, "Disk sliders"): point certificates only; a force
// on a disk's boundary lies on the circle and in FC(center - at); the only negative
// witness for a set with a disk's boundary is pure_only, for mu = 0 and the center at
// the COF.

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

#include "checker.h"

#include "case.h"
#include "certificate_reading.h"
#include "json.h"
#include "line_check.h"
#include "point_check.h"
#include "refutation_check.h"
#include "region_check.h"
#include "sha256.h"

namespace check {
namespace {

// ---------------------------------------------------------------- files

// The whole file, by plain reads: --batch reads two files per certificate, and a stream's
// buffers cost more than the reading. A file of more than max_bytes is malformed (found
// before reading for a regular file, while reading for others).
void slurp_into(const std::string& path, std::string* text, std::size_t max_bytes) {
  auto too_large = [&] {
    return Failure(kMalformed, "malformed: " + path + ": the file is larger than " + std::to_string(max_bytes >> 20) +
                                   " MiB, the checker's limit");
  };
  // Opened without waiting (a named pipe with no writer would block the open), then
  // read as usual (a regular file reads the same either way, so only other files have the
  // flag cleared).
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) throw Failure(kMalformed, "malformed: " + path + ": cannot open the file");
  struct stat st {};
  const bool regular = ::fstat(fd, &st) == 0 && S_ISREG(st.st_mode);
  if (!regular) {
    const int flags = ::fcntl(fd, F_GETFL);
    if (flags < 0 || ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK) < 0) {
      ::close(fd);
      throw Failure(kMalformed, "malformed: " + path + ": cannot read the file");
    }
  }
  // Read straight into the string, sized by fstat (and grown if the file is longer).
  std::size_t size = 0;
  if (regular && st.st_size > 0) size = static_cast<std::size_t>(st.st_size);
  if (size > max_bytes) {
    ::close(fd);
    throw too_large();
  }
  text->resize(size + 1);
  std::size_t have = 0;
  for (;;) {
    if (have == text->size()) text->resize(2 * text->size() + 4096);
    const ssize_t got = ::read(fd, &(*text)[have], text->size() - have);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) {
      ::close(fd);
      text->clear();
      throw Failure(kMalformed, "malformed: " + path + ": cannot read the file");
    }
    if (got == 0) break;
    have += static_cast<std::size_t>(got);
    if (have > max_bytes) {
      ::close(fd);
      text->clear();
      throw too_large();
    }
  }
  ::close(fd);
  text->resize(have);
}

std::string slurp(const std::string& path, std::size_t max_bytes) {
  std::string text;
  slurp_into(path, &text, max_bytes);
  return text;
}

// Runs f; a malformed-input failure gets the file name after "malformed: ".
template <class F>
auto in_file(const std::string& file, F f) -> decltype(f()) {
  try {
    return f();
  } catch (const JsonError& e) {
    throw Failure(kMalformed, "malformed: " + file + ": invalid JSON: " + e.what());
  } catch (const Failure& e) {
    const std::string m = e.what(), prefix = "malformed: ";
    if (e.code != kMalformed || m.compare(0, prefix.size(), prefix) != 0) throw;
    throw Failure(kMalformed, prefix + file + ": " + m.substr(prefix.size()));
  }
}

Case load_case(const std::string& path) {
  const std::string text = slurp(path, kMaxCaseFileBytes);
  return in_file(path, [&] { return read_case(parse_json(text)); });
}

// ---------------------------------------------------------------- the command

// The last case that --batch read: the case file's bytes, the case read from them, its
// fingerprint, its contacts' line geometry and the certified regions established for
// it (each once computed). A case is reused
// only for a file whose bytes are exactly these (compared in full, not by a hash),
// whatever its path, so every verdict is the one a fresh run gives; a case that fails to
// read is never kept. The certificates of one part, checked one after the other, share
// one reading of their case and one computation of each contact's half-spaces.
struct CaseMemo {
  std::string text;
  std::string buffer;  // the case file just read, its storage reused from one read to the next
  std::optional<Case> c;
  std::optional<std::string> fingerprint;
  LineGeometryCache lines;
  RegionMemo regions;
};

// check() once both files are read: the certificate parsed into `root`, the case's bytes
// in m.buffer. The paths name the files in messages.
int check_read(const std::string& cert_path, const Json& root, const std::string& case_path, std::ostream& out,
               CaseMemo& m) {
  std::string& case_text = m.buffer;
  if (!m.c || m.text != case_text) {
    m.c.reset();
    m.fingerprint.reset();
    m.lines.clear();
    m.regions.clear();
    m.c = in_file(case_path, [&] { return read_case(parse_json(case_text)); });
    m.text.swap(case_text);
  }
  const Case& c = *m.c;
  const std::string fingerprint = in_file(cert_path, [&] {
    typed(root, Json::Type::kObject, "(certificate)");
    if (string_at(root, "format", "") != "pushcert-certificate-v1")
      malformed("format: expected \"pushcert-certificate-v1\"");
    return string_at(root, "case_fingerprint", "");
  });
  if (!m.fingerprint) m.fingerprint = sha256_hex(canonical_text(c));
  const std::string& expected = *m.fingerprint;
  if (fingerprint != expected)
    throw Failure(kWrongCase, "wrong case: " + cert_path + ": the certificate's case_fingerprint " + fingerprint +
                                  " is not " + expected + ", the fingerprint of " + case_path);
  const std::string name = in_file(cert_path, [&] { return string_at(root, "case", ""); });
  if (name != c.name)
    throw Failure(kWrongCase, "wrong case: " + cert_path + ": the certificate names case \"" + name + "\", " + case_path +
                                  " is \"" + c.name + "\"");
  const std::string kind = in_file(cert_path, [&] {
    const Json* k = root.find("kind");
    if (!k) return std::string("line");
    const std::string text = typed(*k, Json::Type::kString, "kind").text;
    if (text != "line" && text != "point" && text != "refutation" && text != "certified_region")
      malformed("kind: expected \"line\", \"point\", \"refutation\" or \"certified_region\"");
    return text;
  });
  auto set_text = [](const std::vector<std::string>& ids) {
    std::string set;
    for (const std::string& id : ids) set += (set.empty() ? "" : ",") + id;
    return "{" + set + "}";
  };
  if (kind == "refutation") return in_file(cert_path, [&] { return check_refutation(root, c, out); });
  if (kind == "certified_region") return in_file(cert_path, [&] { return check_certified_region(root, c, out); });
  if (kind == "point") {
    const PointCertificate cert = in_file(cert_path, [&] { return read_point_certificate(root); });
    verify_point_certificate(c, cert);
    if (cert.stlc)
      out << "pushcert-check: all 2 claims established for " << c.name << " " << set_text(cert.contacts)
                << " (point contacts)\n";
    else
      out << "pushcert-check: 1 claim established for " << c.name << " " << set_text(cert.contacts)
                << " (point contacts; stlc undetermined, nothing to check)\n";
    return kOk;
  }
  const LineCertificate cert = in_file(cert_path, [&] { return read_line_certificate(root); });
  verify_line_certificate(c, cert, m.lines, &m.regions);
  out << "pushcert-check: all 4 claims established for " << c.name << " " << set_text(cert.contacts) << "\n";
  return kOk;
}

// Checks one certificate against its case; prints the verdict line on `out` and returns
// kOk, or throws Failure (or another exception, see failure_line). `memo` (--batch only,
// else null) may hold the case of the previous check.
int check(const std::string& cert_path, const std::string& case_path, std::ostream& out, CaseMemo* memo = nullptr) {
  const std::string cert_text = slurp(cert_path, kMaxCertificateFileBytes);
  const Json root = in_file(cert_path, [&] { return parse_json(cert_text); });
  CaseMemo fresh;
  CaseMemo& m = memo ? *memo : fresh;
  slurp_into(case_path, &m.buffer, kMaxCaseFileBytes);
  return check_read(cert_path, root, case_path, out, m);
}

void print_halfspaces(const Case& c) {
  for (const CaseContact& k : c.contacts) {
    if (!k.is_line()) continue;
    const LineGeometry g = line_geometry(c, k);
    std::cout << "contact " << k.id << " a " << str(g.a.x) << " " << str(g.a.y) << " b " << str(g.b.x) << " "
              << str(g.b.y) << " n " << str(g.n.x) << " " << str(g.n.y) << "\n";
    for (const Band& b : g.bands)
      std::cout << "band " << k.id << " " << b.source << " " << str(b.d.x) << " " << str(b.d.y) << " " << str(b.low)
                << " " << str(b.high) << " " << (b.ccw_low ? "low" : "high") << "\n";
    for (std::size_t i = 0; i < 8; ++i)
      std::cout << "halfspace " << k.id << " " << kLabels[i] << " " << str(g.halfspaces[i][0]) << " "
                << str(g.halfspaces[i][1]) << " " << str(g.halfspaces[i][2]) << "\n";
  }
}

void print_generators(const Case& c) {
  for (const CaseContact& k : c.contacts) {
    if (k.is_line()) continue;
    const PointGeometry geometry = point_geometry(c, k);
    if (geometry.disk_boundary)
      std::cout << "no_generators " << k.id << " (a disk's boundary" << (geometry.pure_disk ? ", pure only" : "") << ")\n";
    for (const Vec3& g : geometry.generators)
      std::cout << "generator " << k.id << " " << str(g[0]) << " " << str(g[1]) << " " << str(g[2]) << "\n";
  }
}

// The line a failed check prints on stderr (without its newline) and its exit code, for
// the exception being handled: what main reports for a run on one certificate, and what
// --batch reports for each line.
int failure_line(std::string* line) {
  try {
    throw;
  } catch (const Failure& f) {
    *line = std::string("pushcert-check: ") + f.what();
    return f.code;
  } catch (const std::bad_alloc&) {
    *line = "pushcert-check: malformed: out of memory while reading or checking";
  } catch (const std::exception& e) {
    *line = std::string("pushcert-check: malformed: cannot be checked: ") + e.what();
  } catch (...) {
    *line = "pushcert-check: malformed: cannot be checked";
  }
  return kMalformed;
}

// One certificate checked as `pushcert-check CERT CASE` checks it: its exit code, and
// through *line the line that run prints (stdout on success, stderr otherwise) without
// its final newline. `memo`: see CaseMemo.
int verdict(const std::string& cert_path, const std::string& case_path, CaseMemo* memo, std::string* line) {
  std::ostringstream out;
  int code = kOk;
  try {
    code = check(cert_path, case_path, out, memo);
    *line = out.str();
  } catch (...) {
    code = failure_line(line);
  }
  while (!line->empty() && line->back() == '\n') line->pop_back();
  return code;
}

// --batch LIST: each line of LIST ("-": standard input) names a certificate and its case,
// "CERTIFICATE<TAB>CASE", or "CERTIFICATE CASE" with exactly one space when there is no
// tab. For each line, in order, one line on stdout: the exit code the one-at-a-time run
// would have, a space, and the line it would print; flushed at once, so a client can send
// one request and wait for its answer. A line naming no two paths gets code 1 (bad
// usage). Line breaks inside a message (a contact id may hold one) become spaces, so each
// verdict is one line. Only the last case read is kept from one line to the next, and
// only for a case file of the very same bytes (CaseMemo). Returns the largest
// code of all lines (0: every certificate established), or 1 if LIST cannot be read.
int run_batch(const std::string& list) {
  std::ifstream file;
  if (list != "-") {
    file.open(list, std::ios::binary);
    if (!file) {
      std::cerr << "pushcert-check: " << list << ": cannot open the list\n";
      return kUsage;
    }
  }
  std::istream& in = list == "-" ? std::cin : file;
  int worst = kOk;
  CaseMemo memo;
  std::string request;
  for (std::size_t number = 1; std::getline(in, request); ++number) {
    if (!request.empty() && request.back() == '\r') request.pop_back();
    const std::size_t tab = request.find('\t');
    const std::size_t space = request.find(' ');
    const bool one_space = space != std::string::npos && request.find(' ', space + 1) == std::string::npos;
    const std::size_t split = tab != std::string::npos ? tab : one_space ? space : std::string::npos;
    std::string line;
    int code = kUsage;
    if (split == std::string::npos || split == 0 || split + 1 == request.size() ||
        request.find('\t', split + 1) != std::string::npos) {
      line = "pushcert-check: bad usage: " + list + " line " + std::to_string(number) +
             ": expected CERTIFICATE and CASE separated by a tab (or by the line's only space)";
    } else {
      code = verdict(request.substr(0, split), request.substr(split + 1), &memo, &line);
    }
    std::replace(line.begin(), line.end(), '\n', ' ');
    std::replace(line.begin(), line.end(), '\r', ' ');
    std::cout << code << " " << line << "\n" << std::flush;
    worst = std::max(worst, code);
  }
  if (in.bad()) {
    std::cerr << "pushcert-check: " << list << ": cannot read the list\n";
    return std::max(worst, static_cast<int>(kUsage));
  }
  return worst;
}

const char* kUsageText =
    "usage: pushcert-check CERT.json CASE.json\n"
    "       pushcert-check --batch LIST   (LIST: lines \"CERT.json<TAB>CASE.json\"; - for stdin)\n"
    "       pushcert-check --canonical CASE.json | --fingerprint CASE.json | --halfspaces CASE.json\n"
    "       pushcert-check --generators CASE.json\n"
    "       pushcert-check --sha256 FILE\n"
    "exit: 0 established, 1 bad usage, 2 malformed, 3 refuted, 4 wrong case\n"
    "--batch prints \"CODE MESSAGE\" per line and exits with the largest CODE\n";

int run(int argc, char** argv) {
  const std::string first = argc > 1 ? argv[1] : "";
  if (argc == 2 && (first == "--help" || first == "-h")) {
    std::cout << kUsageText;
    return kOk;
  }
  if (argc == 3 && first == "--batch") return run_batch(argv[2]);
  if (argc == 3 && first == "--sha256") {
    std::cout << sha256_hex(slurp(argv[2], static_cast<std::size_t>(-1))) << "\n";
    return kOk;
  }
  if (argc == 3 && (first == "--canonical" || first == "--fingerprint" || first == "--halfspaces" ||
                    first == "--generators")) {
    const Case c = load_case(argv[2]);
    if (first == "--canonical") std::cout << canonical_text(c);
    if (first == "--fingerprint") std::cout << sha256_hex(canonical_text(c)) << "\n";
    if (first == "--halfspaces") print_halfspaces(c);
    if (first == "--generators") print_generators(c);
    return kOk;
  }
  if (argc != 3 || first.rfind("-", 0) == 0 || std::string(argv[2]).rfind("-", 0) == 0) {
    std::cerr << kUsageText;
    return kUsage;
  }
  return check(argv[1], argv[2], std::cout);
}

}  // namespace

int run_command_line(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (...) {
    std::string line;
    const int code = failure_line(&line);
    std::cerr << line << "\n";
    return code;
  }
}

int verdict_of_texts(const std::string& cert_name, const std::string& cert_text, const std::string& case_name,
                     const std::string& case_text, std::string* line) {
  std::ostringstream out;
  int code = kOk;
  try {
    const Json root = in_file(cert_name, [&] { return parse_json(cert_text); });
    CaseMemo m;
    m.buffer = case_text;
    code = check_read(cert_name, root, case_name, out, m);
    *line = out.str();
  } catch (...) {
    code = failure_line(line);
  }
  while (!line->empty() && line->back() == '\n') line->pop_back();
  return code;
}

}  // namespace check
