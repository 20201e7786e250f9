#include "app/adversary_cli.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>

#include "app/checker_process.h"
#include "geometry/velocity.h"
#include "reports/case_reader.h"
#include "reports/rational_literal.h"
#include "reports/stable_json.h"

namespace pushcert::cli {

FlagArg split_flag(const std::string& arg) {
  if (arg.size() > 2 && arg[0] == '-' && arg[1] == '-') {
    const std::size_t eq = arg.find('=');
    if (eq != std::string::npos) return {arg.substr(0, eq), arg.substr(eq + 1)};
  }
  return {arg, std::nullopt};
}

bool ArgCursor::next() {
  if (started_) ++i_;
  started_ = true;
  if (i_ >= args_.size()) return false;
  current_ = split_flag(args_[i_]);
  return true;
}

std::optional<std::string> ArgCursor::value() {
  if (current_.inline_value) return current_.inline_value;
  if (i_ + 1 >= args_.size()) {
    err_ << "pushcert " << command_ << ": " << current_.flag << " needs a value\n";
    return std::nullopt;
  }
  return args_[++i_];
}

std::optional<long> ArgCursor::count(long lo, long hi) {
  const std::optional<std::string> v = value();
  if (!v) return std::nullopt;
  std::optional<long> n;
  try {
    std::size_t used = 0;
    const long x = std::stol(*v, &used);
    if (used == v->size() && x >= lo && x <= hi) n = x;
  } catch (const std::exception&) {
  }
  if (!n) err_ << "pushcert " << command_ << ": " << current_.flag << ": '" << *v << "' is not an integer in [" << lo
               << ", " << hi << "]\n";
  return n;
}

int map_flag(ArgCursor& a, const std::string& command, MapOptions& map, std::ostream& err) {
  if (a.flag() == "--grid") {
    const auto n = a.count(1, 2000);
    if (!n) return -1;
    map.grid = static_cast<int>(*n);
  } else if (a.flag() == "--samples") {
    const auto n = a.count(3, 1000000);
    if (!n) return -1;
    map.samples = static_cast<std::size_t>(*n);
  } else if (a.flag() == "--translations") {
    const auto n = a.count(0, 100000);
    if (!n) return -1;
    map.translations = static_cast<int>(*n);
  } else if (a.flag() == "--threads") {
    const auto n = a.count(1, 64);
    if (!n) return -1;
    map.threads = static_cast<int>(*n);
  } else if (a.flag() == "--window") {
    const std::optional<std::string> v = a.value();
    if (!v) return -1;
    std::string why;
    const auto w = parse_rational_list(*v, 3, &why);
    if (!w) {
      err << "pushcert " << command << ": --window: " << why << "\n";
      return -1;
    }
    if (sign((*w)[2]) <= 0) {
      err << "pushcert " << command << ": --window: the side must be positive\n";
      return -1;
    }
    map.xmin = (*w)[0];
    map.ymin = (*w)[1];
    map.side = (*w)[2];
  } else {
    return 0;
  }
  return 1;
}

bool ArgCursor::case_file(std::string& file) {
  if (arg().size() > 1 && arg()[0] == '-') {
    err_ << "pushcert " << command_ << ": unknown option '" << arg() << "'\n";
    return false;
  }
  if (!file.empty()) {
    err_ << "pushcert " << command_ << ": one case file only (got '" << file << "' and '" << arg() << "')\n";
    return false;
  }
  file = arg();
  return true;
}

bool ArgCursor::required(bool given, const std::string& what) {
  if (!given) err_ << "pushcert " << command_ << ": " << what << " is required\n";
  return given;
}

std::optional<std::vector<Rational>> parse_rational_list(const std::string& text, std::size_t count,
                                                         std::string* why) {
  std::vector<Rational> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string part = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    std::string reason;
    const std::optional<Rational> q = parse_rational_literal(part, &reason);
    if (!q) {
      *why = "component " + std::to_string(out.size() + 1) + " ('" + part + "'): " + reason;
      return std::nullopt;
    }
    out.push_back(*q);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (out.size() != count) {
    *why = "expected " + std::to_string(count) + " comma-separated numbers, got " + std::to_string(out.size());
    return std::nullopt;
  }
  return out;
}

std::optional<std::size_t> find_line_contact(const Case& c, const std::string& id, const std::string& command,
                                             std::ostream& err) {
  std::string known;
  for (std::size_t i = 0; i < c.contacts.size(); ++i) {
    if (c.contacts[i].id == id) {
      if (c.contacts[i].type != ContactSpec::Type::kLine) {
        err << "pushcert " << command << ": error: contacts[" << i << "] ('" << id
            << "') is not a line contact; the adversary probes line contacts\n";
        return std::nullopt;
      }
      return i;
    }
    known += (known.empty() ? "" : ", ") + c.contacts[i].id;
  }
  err << "pushcert " << command << ": error: --contact: no contact with id '" << id << "' (the case has: " << known
      << ")\n";
  return std::nullopt;
}

int DirectionFlags::read(ArgCursor& a) {
  std::optional<std::string>* slot = a.flag() == "--direction"     ? &direction
                                     : a.flag() == "--cor"         ? &cor
                                     : a.flag() == "--sense"       ? &sense
                                     : a.flag() == "--translation" ? &translation
                                                                   : nullptr;
  if (slot == nullptr) return 0;
  *slot = a.value();
  return slot->has_value() ? 1 : -1;
}

bool DirectionFlags::check(const std::string& command, std::ostream& err) const {
  const int given = (direction ? 1 : 0) + (cor ? 1 : 0) + (translation ? 1 : 0);
  if (given != 1) {
    err << "pushcert " << command << ": give exactly one of --direction, --cor (with --sense), --translation\n";
    return false;
  }
  if (cor && !sense) {
    err << "pushcert " << command << ": --cor needs --sense ccw|cw\n";
    return false;
  }
  if (sense && !cor) {
    err << "pushcert " << command << ": --sense goes with --cor\n";
    return false;
  }
  if (sense && *sense != "ccw" && *sense != "cw") {
    err << "pushcert " << command << ": --sense: '" << *sense << "' is not ccw or cw\n";
    return false;
  }
  return true;
}

std::optional<Vec3> DirectionFlags::resolve(const std::string& command, std::ostream& err) const {
  std::string why;
  if (direction) {
    const auto v = parse_rational_list(*direction, 3, &why);
    if (!v) {
      err << "pushcert " << command << ": --direction: " << why << "\n";
      return std::nullopt;
    }
    const Vec3 d{(*v)[0], (*v)[1], (*v)[2]};
    if (is_zero(d)) {
      err << "pushcert " << command << ": --direction: the zero twist is not a direction\n";
      return std::nullopt;
    }
    return d;
  }
  if (translation) {
    const auto v = parse_rational_list(*translation, 2, &why);
    if (!v) {
      err << "pushcert " << command << ": --translation: " << why << "\n";
      return std::nullopt;
    }
    if (sign((*v)[0]) == 0 && sign((*v)[1]) == 0) {
      err << "pushcert " << command << ": --translation: the zero vector is not a direction\n";
      return std::nullopt;
    }
    return Vec3{(*v)[0], (*v)[1], Rational(0)};
  }
  const auto c = parse_rational_list(*cor, 2, &why);
  if (!c) {
    err << "pushcert " << command << ": --cor: " << why << "\n";
    return std::nullopt;
  }
  return rotation_about(Vec2{(*c)[0], (*c)[1]}, Rational(*sense == "ccw" ? 1 : -1));
}

bool wants_help(const std::vector<std::string>& args) {
  for (const std::string& a : args)
    if (a == "--help" || a == "-h") return true;
  return false;
}

std::optional<LineContactCase> load_line_contact(const std::string& case_file, const std::string& id,
                                                 const std::string& command, std::ostream& err) {
  std::optional<Case> c;
  try {
    c = read_case_file(case_file);
  } catch (const CaseError& e) {
    err << "pushcert: error: " << case_file << ": " << e.what() << "\n";
    return std::nullopt;
  }
  const std::optional<std::size_t> index = find_line_contact(*c, id, command, err);
  if (!index) return std::nullopt;
  std::vector<ContactStable> stable = analyze_stable(*c);
  return LineContactCase{std::move(*c), std::move(stable), *index};
}

std::optional<std::string> check_refutation(const nlohmann::ordered_json& doc, const std::string& case_file,
                                            std::string* verdict) {
  const std::string text = format_json(doc) + "\n";
  std::string path = (std::filesystem::temp_directory_path() / "pushcert-probe-XXXXXX").string();
  const int fd = mkstemp(path.data());
  if (fd < 0) return std::string("cannot create a temporary file");
  const bool written = write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size());
  close(fd);
  if (!written) {
    std::filesystem::remove(path);
    return std::string("cannot write a temporary file");
  }
  const int code = run_checker(path, case_file, verdict);
  std::filesystem::remove(path);
  if (code != 0) return "exit " + std::to_string(code) + ": " + *verdict;
  return std::nullopt;
}

}  // namespace pushcert::cli
