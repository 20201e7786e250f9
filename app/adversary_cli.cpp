#include "app/adversary_cli.h"

#include "reports/rational_literal.h"

namespace pushcert::cli {

FlagArg split_flag(const std::string& arg) {
  if (arg.size() > 2 && arg[0] == '-' && arg[1] == '-') {
    const std::size_t eq = arg.find('=');
    if (eq != std::string::npos) return {arg.substr(0, eq), arg.substr(eq + 1)};
  }
  return {arg, std::nullopt};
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

}  // namespace pushcert::cli
