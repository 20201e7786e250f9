// pushcert-check: the contact set of a line-contact or point-contact certificate, checked
// against its case.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "case.h"

namespace check {

// The contact set of a certificate: known contacts of the case of the certificate's
// kind (line, or point-type), each once, in case order; `geometry` of each, by id.
template <class Geometry, class Make>
std::map<std::string, Geometry> contact_set(const Case& c, const std::vector<std::string>& ids, bool line_set,
                                            Make make) {
  std::map<std::string, Geometry> out;
  std::size_t last = 0;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    const std::string& id = ids[i];
    const std::string here = "contacts[" + std::to_string(i) + "]: ";
    const CaseContact* k = c.find(id);
    if (!k) refuted(here + "the case has no contact \"" + id + "\"");
    if (line_set && !k->is_line())
      refuted(here + "\"" + id + "\" is a point contact; the set holds line contacts only");
    if (!line_set && k->is_line())
      refuted(here + "\"" + id + "\" is a line contact; a point certificate's set holds point-type contacts only");
    if (out.count(id)) refuted(here + "\"" + id + "\" is listed twice");
    const std::size_t pos = static_cast<std::size_t>(k - c.contacts.data());
    if (i > 0 && pos < last) refuted(here + "\"" + id + "\" is not in case order");
    last = pos;
    out.emplace(id, make(*k));
  }
  return out;
}

}  // namespace check
